//! CLI tests for `ahv dynamics`.
