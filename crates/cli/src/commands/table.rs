//! CSV tables in `trajectory.csv`'s columns (`poses`, `verify`): the header names the columns,
//! the caller names the ones it needs, every other column is ignored.

use crate::io::{CliError, CliResult};
use std::path::Path;

/// Most rows read (a trajectory of a long run is about this size).
pub const MAX_ROWS: usize = 1_000_000;

/// The rows of `path`, each the values of `columns` in that order. A missing column, a short
/// row or a value that is not a finite number is an error naming the file, row and column;
/// `hint` lists the columns expected.
pub fn read_columns(path: &Path, columns: &[String], hint: &str) -> CliResult<Vec<Vec<f64>>> {
    let text = safe_mra::input::read_text(path, safe_mra::input::Kind::Table)
        .map_err(|e| CliError(format!("{}: {e}", path.display())))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines
        .next()
        .ok_or_else(|| CliError(format!("{}: empty (no header)", path.display())))?
        .split(',')
        .map(str::trim)
        .collect();
    let at: Vec<usize> = columns
        .iter()
        .map(|name| {
            header.iter().position(|h| h == name).ok_or_else(|| {
                CliError(format!(
                    "{}: no column {name:?} (expected: {hint})",
                    path.display()
                ))
            })
        })
        .collect::<CliResult<_>>()?;
    let mut rows = Vec::new();
    for (r, line) in lines.enumerate() {
        if r >= MAX_ROWS {
            return Err(CliError(format!(
                "{}: more than {MAX_ROWS} rows",
                path.display()
            )));
        }
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let row = at
            .iter()
            .map(|&c| {
                let f = fields.get(c).ok_or_else(|| {
                    CliError(format!(
                        "{}: row {}: no value for column {:?}",
                        path.display(),
                        r + 1,
                        header[c]
                    ))
                })?;
                f.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| {
                        CliError(format!(
                            "{}: row {}, column {:?}: {f:?} is not a finite number",
                            path.display(),
                            r + 1,
                            header[c]
                        ))
                    })
            })
            .collect::<CliResult<Vec<f64>>>()?;
        rows.push(row);
    }
    Ok(rows)
}
