//! A table of named numeric columns ([`Table`]: the aerodynamic and engine tables that the fits
//! read) and the design of a term list on it. It imports the crate's error type, the least
//! squares' [`Design`] and the term lists only, so that the fits of a set (`fitset`) and of its
//! rate entries (`rates`) can both read tables without an import circle; `fitset` re-exports
//! it under its old path.

use crate::error::{Error, Result};
use crate::lstsq::Design;
use crate::terms::TermList;
use std::collections::BTreeMap;

/// A table of named numeric columns of equal length.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    columns: BTreeMap<String, Vec<f64>>,
    rows: usize,
}

impl Table {
    /// A table from columns; every column must have the same length and finite values.
    pub fn new(columns: BTreeMap<String, Vec<f64>>) -> Result<Table> {
        let rows = columns.values().next().map_or(0, |c| c.len());
        for (n, c) in &columns {
            if c.len() != rows {
                return Err(Error::invalid(
                    format!("column {n:?} length"),
                    c.len(),
                    format!("the same as the others ({rows})"),
                ));
            }
            if let Some(k) = c.iter().position(|v| !v.is_finite()) {
                return Err(Error::invalid(
                    format!("column {n:?} row {}", k + 1),
                    c[k],
                    "a finite number",
                ));
            }
        }
        Ok(Table { columns, rows })
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// A column by name.
    pub fn column(&self, name: &str) -> Result<&[f64]> {
        self.columns.get(name).map(|c| c.as_slice()).ok_or_else(|| {
            Error::invalid(
                "column",
                format!("{name:?}"),
                format!(
                    "one of the table's columns ({})",
                    self.columns.keys().cloned().collect::<Vec<_>>().join(", ")
                ),
            )
        })
    }

    /// Column names in order.
    pub fn names(&self) -> Vec<&str> {
        self.columns.keys().map(String::as_str).collect()
    }

    /// The design of `terms` (compiled against any names: those must be columns).
    pub fn design(&self, terms: &TermList) -> Result<Design> {
        let cols = terms
            .names()
            .iter()
            .map(|n| self.column(n))
            .collect::<Result<Vec<_>>>()?;
        let (rows, data) = terms.design_row_major(&cols)?;
        // An all-constant term list over no column has zero-length columns: use the row count.
        if terms.names().is_empty() && self.rows > 0 {
            let mut row = vec![0.0; terms.len()];
            terms.eval_into(&[], &mut row);
            let data = row.repeat(self.rows);
            return Design::new(self.rows, terms.len(), data);
        }
        Design::new(rows, terms.len(), data)
    }
}
