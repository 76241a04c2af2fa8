//! CLI tests for `ahv aero`.
