"""Per-part stage: propose candidate programs, execute and score them, refine the best, keep the winners."""
