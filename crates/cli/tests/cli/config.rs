//! CLI tests for `ahv config`.
