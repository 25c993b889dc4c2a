"""Input stage: a point file or mesh read into points, normals and part ids, and the cloud checked and mapped
into the working frame."""
