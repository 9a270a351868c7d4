# Benchmarks of the model module.
