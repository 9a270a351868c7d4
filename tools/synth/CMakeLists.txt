# Synthetic analytic bodies and their sections: test data for tests, benchmarks and the demo.
