//! Cross-crate integration tests: one binary, one module per invariant (`issue_NNN_*`).
