# Benchmarks of the mesh module.
