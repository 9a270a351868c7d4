# Benchmarks of the normals module.
