//! CLI tests for `ahv engine`.
