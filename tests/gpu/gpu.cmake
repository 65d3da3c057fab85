# GPU tests
