"""3D scenes (pyvista) for point clouds and part meshes, shared by the studio windows."""
