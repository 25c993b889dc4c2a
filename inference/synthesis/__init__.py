"""Program synthesis: probabilistic part programs, procedural indoor objects and the datasets built from them."""
