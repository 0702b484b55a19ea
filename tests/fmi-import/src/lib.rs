//! Integration tests live in tests/; they load the packaged .fmu files as a tool would.
