//! CLI tests for `ahv geometry`.
