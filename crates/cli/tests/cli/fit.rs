//! CLI tests for `ahv fit`.
