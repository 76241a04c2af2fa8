//! Cross-crate integration tests: one binary, one module per invariant (`issue_NNN_*`).

mod issue_014_typed_reports;
mod issue_017_any_model;
mod issue_017_rate_damping;
mod issue_028_hostile_input;
mod module_cycles;
