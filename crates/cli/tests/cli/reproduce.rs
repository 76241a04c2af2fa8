//! CLI tests for `ahv reproduce`.
