//! Reading inputs and writing outputs, with errors that name the file.

use std::fmt;
use std::path::Path;

/// A CLI error: the message says which file or field and what is wrong.
#[derive(Debug)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl From<safe_mra::Error> for CliError {
    fn from(e: safe_mra::Error) -> Self {
        CliError(e.to_string())
    }
}

/// Result of a CLI command.
pub type CliResult<T> = Result<T, CliError>;

/// Reads a file (a regular file within the size cap of `kind`), or stdin for `-` (at most
/// the same number of bytes).
pub fn read_input(path: &str, kind: safe_mra::input::Kind) -> CliResult<String> {
    if path == "-" {
        let mut s = String::new();
        let cap = kind.cap();
        std::io::Read::read_to_string(&mut std::io::Read::take(std::io::stdin(), cap + 1), &mut s)
            .map_err(|e| CliError(format!("<stdin>: cannot read: {e}")))?;
        if s.len() as u64 > cap {
            return Err(CliError(format!(
                "<stdin>: more than {} MiB; refused",
                cap >> 20
            )));
        }
        Ok(s)
    } else {
        safe_mra::input::read_text(std::path::Path::new(path), kind)
            .map_err(|e| CliError(format!("{path}: {e}")))
    }
}

/// Writes a file, creating its directory.
pub fn write_file(path: &Path, contents: &[u8]) -> CliResult<()> {
    if let Some(dir) = path.parent()
        && !dir.as_os_str().is_empty()
    {
        std::fs::create_dir_all(dir)
            .map_err(|e| CliError(format!("{}: cannot create: {e}", dir.display())))?;
    }
    std::fs::write(path, contents)
        .map_err(|e| CliError(format!("{}: cannot write: {e}", path.display())))
}

/// Serializes to pretty JSON.
pub fn to_json<T: serde::Serialize>(v: &T) -> String {
    serde_json::to_string_pretty(v).expect("serializable") + "\n"
}
