"""The learned family prior: part points -> each program family's probability (numpy inference, KB of weights).

``features`` (the part's invariant shape descriptor), ``classifier`` (the MLP and its safetensors file),
``train`` (numpy training on a synthesized part dataset, resumable), ``card`` (the model card). The part
search uses it through ``inference.reconstruct.fit.prior_stages``.
"""
