"""Numpy geometry the stages and proposers share: frames and PCA (one convention), normals, neighbourhoods,
closed-form, moment and signed-distance primitive fits, curve skeletons, Bezier profiles."""
