# CPU reference tests (tests/unit/ref_test.cpp).
