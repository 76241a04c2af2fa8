//! US Standard Atmosphere 1976, 0–86 km geometric altitude (issue 6; being built).
