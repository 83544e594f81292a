# Benchmarks (not tests): print figures with the device that produced them.
