"""Point cloud to code: I/O and sampling, metrics, shape tokenizer + language model, assembly and fitting."""
