"""Numpy geometry the stages and proposers share: neighbourhoods, closed-form and signed-distance primitive
fits, skeletons, Bezier profiles."""
