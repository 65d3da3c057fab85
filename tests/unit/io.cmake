# I/O tests (tests/unit/io_test.cpp).
