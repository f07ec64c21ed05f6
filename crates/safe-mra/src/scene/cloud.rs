//! Point clouds from files: PLY (ASCII and binary little-endian), PCD (ASCII and binary) and
//! plain text (`.xyz`, `.csv`, `.txt`: x y z per line, separated by spaces or commas). Only the
//! `x`, `y`, `z` of each point are read; every other property is skipped. Hand-written because
//! these readers are small and must bound what a hostile file can make them allocate and report
//! exactly what is wrong (the PLY and PCD crates panic or allocate the header's count).

use std::path::Path;

/// Most points read from one file.
pub const MAX_CLOUD_POINTS: usize = 20_000_000;

/// The points of the cloud at `path`. Errors name the file and the problem.
pub fn read(path: &Path) -> Result<Vec<[f64; 3]>, String> {
    let bytes = crate::input::read_bytes(path, crate::input::Kind::Cloud)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    parse(&bytes, &ext).map_err(|e| format!("{}: {e}", path.display()))
}

/// The points of a cloud file's contents; `format` is its extension (`ply`, `pcd`, `xyz`,
/// `csv` or `txt`). Every point is finite and there is at least one.
pub fn parse(bytes: &[u8], format: &str) -> Result<Vec<[f64; 3]>, String> {
    let pts = match format {
        "ply" => ply(bytes),
        "pcd" => pcd(bytes),
        "xyz" | "csv" | "txt" => text(bytes),
        other => Err(format!(
            "a .{other} file: point clouds are .ply, .pcd, .xyz, .csv or .txt"
        )),
    }?;
    if let Some(i) = pts.iter().position(|p| !p.iter().all(|c| c.is_finite())) {
        return Err(format!(
            "point {i} is not finite ({:?}); remove NaN and infinite points",
            pts[i]
        ));
    }
    if pts.is_empty() {
        return Err("the cloud has no points".into());
    }
    Ok(pts)
}

/// The header: its lines (text) and where the data starts.
fn header(bytes: &[u8], end: &str) -> Result<(Vec<String>, usize), String> {
    let mut lines = Vec::new();
    let mut at = 0;
    while at < bytes.len() {
        let nl = bytes[at..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |p| at + p);
        let line = std::str::from_utf8(&bytes[at..nl])
            .map_err(|_| "the header is not text".to_string())?
            .trim()
            .to_string();
        at = (nl + 1).min(bytes.len());
        let done = line.split_whitespace().next() == Some(end);
        lines.push(line);
        if done {
            return Ok((lines, at));
        }
        if lines.len() > 10_000 {
            break;
        }
    }
    Err(format!("no `{end}` line: a truncated or wrong header"))
}

fn count(v: &str, what: &str) -> Result<usize, String> {
    let n: usize = v
        .parse()
        .map_err(|_| format!("{what}: {v:?} is not a count"))?;
    if n > MAX_CLOUD_POINTS {
        return Err(format!("{what}: {n} points; at most {MAX_CLOUD_POINTS}"));
    }
    Ok(n)
}

/// A scalar type's size in bytes and how to read it (little-endian).
#[derive(Clone, Copy, Debug)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn ply(name: &str) -> Option<Self> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }
    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
    fn read(self, b: &[u8]) -> f64 {
        match self {
            Scalar::I8 => b[0] as i8 as f64,
            Scalar::U8 => b[0] as f64,
            Scalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F64 => f64::from_le_bytes([b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7]]),
        }
    }
}

/// Byte offsets (binary) or column indices (ASCII) of x, y, z in a record.
fn xyz_slots(names: &[&str]) -> Result<[usize; 3], String> {
    let mut out = [usize::MAX; 3];
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        out[k] = names
            .iter()
            .position(|n| n == axis)
            .ok_or_else(|| format!("no `{axis}` property"))?;
    }
    Ok(out)
}

fn ascii_points(
    body: &[u8],
    n: usize,
    columns: usize,
    slots: [usize; 3],
    what: &str,
) -> Result<Vec<[f64; 3]>, String> {
    let text = std::str::from_utf8(body).map_err(|_| format!("the {what} data is not text"))?;
    let mut out = Vec::with_capacity(n.min(1 << 20));
    for line in text.lines() {
        if out.len() == n {
            break;
        }
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let vals: Vec<&str> = line.split_ascii_whitespace().collect();
        if vals.len() < columns {
            return Err(format!(
                "point {}: {} values, the header says {columns}",
                out.len(),
                vals.len()
            ));
        }
        let mut p = [0.0; 3];
        for k in 0..3 {
            let v = vals[slots[k]];
            p[k] = parse_number(v)
                .ok_or_else(|| format!("point {}: {v:?} is not a number", out.len()))?;
        }
        out.push(p);
    }
    if out.len() < n {
        return Err(format!(
            "truncated: the header says {n} points, the file has {}",
            out.len()
        ));
    }
    let extra = text
        .lines()
        .filter(|l| !l.trim().is_empty())
        .count()
        .saturating_sub(n);
    if extra > 0 {
        return Err(format!(
            "the data has {extra} lines beyond the {n} points the header counts"
        ));
    }
    Ok(out)
}

/// A number, with `nan` and `inf` as the files write them (rejected later, by name).
fn parse_number(v: &str) -> Option<f64> {
    v.parse::<f64>()
        .ok()
        .or_else(|| match v.to_ascii_lowercase().as_str() {
            "nan" | "-nan" => Some(f64::NAN),
            _ => None,
        })
}

fn binary_points(
    body: &[u8],
    n: usize,
    stride: usize,
    at: [(usize, Scalar); 3],
) -> Result<Vec<[f64; 3]>, String> {
    let need = n.checked_mul(stride).ok_or("too many points")?;
    if body.len() < need {
        return Err(format!(
            "truncated: the header says {n} points ({need} bytes), the file has {} bytes of data",
            body.len()
        ));
    }
    Ok((0..n)
        .map(|i| {
            let r = &body[i * stride..];
            [
                at[0].1.read(&r[at[0].0..]),
                at[1].1.read(&r[at[1].0..]),
                at[2].1.read(&r[at[2].0..]),
            ]
        })
        .collect())
}

/// A PLY property: a scalar, or a list (its count's type and its items' type).
#[derive(Clone, Copy, Debug)]
enum PlyProp {
    Scalar(Scalar),
    List(Scalar, Scalar),
}

/// A PLY element of the header: name, count, properties (name, kind).
struct PlyElement {
    name: String,
    count: usize,
    props: Vec<(String, PlyProp)>,
}

impl PlyElement {
    /// The size of one record when every property is a scalar.
    fn fixed_size(&self) -> Option<usize> {
        self.props.iter().try_fold(0usize, |s, (_, p)| match p {
            PlyProp::Scalar(t) => Some(s + t.size()),
            PlyProp::List(..) => None,
        })
    }

    /// The bytes of this element's `count` records starting at `at` in a binary body (lists
    /// read record by record, bounded by the body).
    fn binary_len(&self, body: &[u8], at: usize) -> Result<usize, String> {
        let trunc = || format!("truncated inside element `{}`", self.name);
        if let Some(size) = self.fixed_size() {
            return self.count.checked_mul(size).ok_or_else(trunc);
        }
        let mut off = at;
        for _ in 0..self.count {
            for (_, p) in &self.props {
                match p {
                    PlyProp::Scalar(t) => off += t.size(),
                    PlyProp::List(ct, it) => {
                        let b = body.get(off..off + ct.size()).ok_or_else(trunc)?;
                        let n = ct.read(b);
                        if !(n >= 0.0 && n.fract() == 0.0) {
                            return Err(format!("element `{}`: a list count of {n}", self.name));
                        }
                        off = (n as usize)
                            .checked_mul(it.size())
                            .and_then(|l| l.checked_add(off + ct.size()))
                            .filter(|&e| e <= body.len())
                            .ok_or_else(trunc)?;
                    }
                }
            }
            if off > body.len() {
                return Err(trunc());
            }
        }
        Ok(off - at)
    }
}

/// PLY, ASCII or binary little-endian. The header's elements must account for the data
/// exactly: a header that counts fewer vertices than the file holds would drop obstacles, so
/// data beyond the declared elements is an error, as is a second `element vertex`.
fn ply(bytes: &[u8]) -> Result<Vec<[f64; 3]>, String> {
    if !bytes.starts_with(b"ply") {
        return Err("not a PLY file (it does not start with `ply`)".into());
    }
    let (lines, start) = header(bytes, "end_header")?;
    let mut format = None;
    let mut elements: Vec<PlyElement> = Vec::new();
    for line in &lines[1..] {
        let w: Vec<&str> = line.split_whitespace().collect();
        match w.first().copied() {
            Some("format") => format = w.get(1).map(|s| s.to_string()),
            Some("element") => {
                let (name, n) = match (w.get(1), w.get(2)) {
                    (Some(a), Some(b)) => (*a, count(b, "element count")?),
                    _ => return Err(format!("malformed line {line:?}")),
                };
                if name == "vertex" && elements.iter().any(|e| e.name == "vertex") {
                    return Err("two `element vertex` in the header".into());
                }
                elements.push(PlyElement {
                    name: name.to_string(),
                    count: n,
                    props: Vec::new(),
                });
            }
            Some("property") => {
                let el = elements.last_mut().ok_or("a property before any element")?;
                let ty =
                    |t: &str| Scalar::ply(t).ok_or_else(|| format!("unknown property type {t:?}"));
                let (prop, name) = if w.get(1) == Some(&"list") {
                    match (w.get(2), w.get(3), w.get(4)) {
                        (Some(c), Some(i), Some(n)) => (PlyProp::List(ty(c)?, ty(i)?), *n),
                        _ => return Err(format!("malformed line {line:?}")),
                    }
                } else {
                    match (w.get(1), w.get(2)) {
                        (Some(t), Some(n)) => (PlyProp::Scalar(ty(t)?), *n),
                        _ => return Err(format!("malformed line {line:?}")),
                    }
                };
                if el.name == "vertex" && matches!(prop, PlyProp::List(..)) {
                    return Err("a list property on `vertex` is not supported".into());
                }
                el.props.push((name.to_string(), prop));
            }
            _ => {}
        }
    }
    let vi = elements
        .iter()
        .position(|e| e.name == "vertex")
        .ok_or("no `element vertex`")?;
    let vertex = &elements[vi];
    let n = vertex.count;
    let names: Vec<&str> = vertex.props.iter().map(|p| p.0.as_str()).collect();
    let slots = xyz_slots(&names)?;
    let body = &bytes[start..];
    match format.as_deref() {
        Some("ascii") => {
            let text =
                std::str::from_utf8(body).map_err(|_| "the PLY data is not text".to_string())?;
            // one record per non-blank line
            let mut records = text.lines().filter(|l| !l.trim().is_empty());
            let before: usize = elements[..vi].iter().map(|e| e.count).sum();
            for _ in 0..before {
                records
                    .next()
                    .ok_or("truncated before the vertices".to_string())?;
            }
            let mut out = Vec::with_capacity(n.min(1 << 20));
            for line in records.by_ref().take(n) {
                let vals: Vec<&str> = line.split_ascii_whitespace().collect();
                if vals.len() != vertex.props.len() {
                    return Err(format!(
                        "point {}: {} values, the header says {}",
                        out.len(),
                        vals.len(),
                        vertex.props.len()
                    ));
                }
                let mut p = [0.0; 3];
                for k in 0..3 {
                    let v = vals[slots[k]];
                    p[k] = parse_number(v)
                        .ok_or_else(|| format!("point {}: {v:?} is not a number", out.len()))?;
                }
                out.push(p);
            }
            if out.len() < n {
                return Err(format!(
                    "truncated: the header says {n} points, the file has {}",
                    out.len()
                ));
            }
            let after: usize = elements[vi + 1..].iter().map(|e| e.count).sum();
            let rest = records.count();
            if rest != after {
                return Err(format!(
                    "the data has {rest} lines after the {n} vertices where the header's later elements have {after}: the header counts the vertices wrong"
                ));
            }
            Ok(out)
        }
        Some("binary_little_endian") => {
            let mut offset = 0usize;
            for e in &elements[..vi] {
                offset = offset
                    .checked_add(e.binary_len(body, offset)?)
                    .ok_or("too large")?;
            }
            let data = body.get(offset..).ok_or("truncated before the vertices")?;
            let mut at = Vec::new();
            let mut off = 0;
            for (_, p) in &vertex.props {
                if let PlyProp::Scalar(s) = p {
                    at.push((off, *s));
                    off += s.size();
                }
            }
            let out = binary_points(data, n, off, [at[slots[0]], at[slots[1]], at[slots[2]]])?;
            let mut end = offset + n * off;
            for e in &elements[vi + 1..] {
                end = end
                    .checked_add(e.binary_len(body, end)?)
                    .ok_or("too large")?;
            }
            // a writer's trailing newline is not data; anything else is
            let trailing = &body[end.min(body.len())..];
            if end > body.len()
                || (trailing.len() >= off.max(1) || !trailing.iter().all(u8::is_ascii_whitespace))
            {
                return Err(format!(
                    "the data has {} bytes beyond the elements the header declares: the header counts the vertices wrong",
                    body.len() - end.min(body.len())
                ));
            }
            Ok(out)
        }
        Some("binary_big_endian") => Err(
            "binary big-endian PLY is not supported (ASCII and binary little-endian are)".into(),
        ),
        other => Err(format!("unknown PLY format {other:?}")),
    }
}

fn pcd(bytes: &[u8]) -> Result<Vec<[f64; 3]>, String> {
    let (lines, start) = header(bytes, "DATA")?;
    let get = |key: &str| -> Option<Vec<&str>> {
        lines
            .iter()
            .find(|l| l.split_whitespace().next() == Some(key))
            .map(|l| l.split_whitespace().skip(1).collect())
    };
    let fields = get("FIELDS").ok_or("no FIELDS line")?;
    let sizes: Vec<usize> = get("SIZE")
        .ok_or("no SIZE line")?
        .iter()
        .map(|s| s.parse().map_err(|_| format!("SIZE {s:?}")))
        .collect::<Result<_, _>>()?;
    let types = get("TYPE").ok_or("no TYPE line")?;
    let counts: Vec<usize> = match get("COUNT") {
        Some(c) => c
            .iter()
            .map(|s| s.parse().map_err(|_| format!("COUNT {s:?}")))
            .collect::<Result<_, _>>()?,
        None => vec![1; fields.len()],
    };
    if sizes.len() != fields.len() || types.len() != fields.len() || counts.len() != fields.len() {
        return Err("FIELDS, SIZE, TYPE and COUNT have different lengths".into());
    }
    let n = match get("POINTS") {
        Some(p) if !p.is_empty() => count(p[0], "POINTS")?,
        _ => {
            let w = get("WIDTH")
                .and_then(|v| v.first().map(|s| count(s, "WIDTH")))
                .transpose()?
                .unwrap_or(0);
            let h = get("HEIGHT")
                .and_then(|v| v.first().map(|s| count(s, "HEIGHT")))
                .transpose()?
                .unwrap_or(1);
            count(&(w * h).to_string(), "WIDTH x HEIGHT")?
        }
    };
    let slots = xyz_slots(&fields)?;
    let data = get("DATA")
        .and_then(|d| d.first().map(|s| s.to_string()))
        .unwrap_or_default();
    let body = &bytes[start..];
    match data.as_str() {
        "ascii" => {
            // a field with COUNT c takes c columns
            let mut col = Vec::new();
            let mut c = 0;
            for k in &counts {
                col.push(c);
                c += k;
            }
            ascii_points(
                body,
                n,
                c,
                [col[slots[0]], col[slots[1]], col[slots[2]]],
                "PCD",
            )
        }
        "binary" | "binary_compressed" => {
            let mut at = Vec::new();
            let mut off = 0;
            for i in 0..fields.len() {
                let s = match (types[i], sizes[i]) {
                    ("F", 4) => Scalar::F32,
                    ("F", 8) => Scalar::F64,
                    ("I", 1) => Scalar::I8,
                    ("U", 1) => Scalar::U8,
                    ("I", 2) => Scalar::I16,
                    ("U", 2) => Scalar::U16,
                    ("I", 4) => Scalar::I32,
                    ("U", 4) => Scalar::U32,
                    (t, s) if slots.contains(&i) => {
                        return Err(format!(
                            "field {} has TYPE {t} SIZE {s}; x, y, z must be F 4/8 or I/U 1/2/4",
                            fields[i]
                        ));
                    }
                    _ => Scalar::U8,
                };
                at.push((off, s));
                off = sizes[i]
                    .checked_mul(counts[i])
                    .and_then(|b| b.checked_add(off))
                    .ok_or("SIZE x COUNT overflows")?;
            }
            let xyz = [at[slots[0]], at[slots[1]], at[slots[2]]];
            if data == "binary" {
                let need = n.checked_mul(off).ok_or("too many points")?;
                if body.len() > need && !body[need..].iter().all(u8::is_ascii_whitespace) {
                    return Err(format!(
                        "the data has {} bytes beyond the {n} points the header counts",
                        body.len() - need
                    ));
                }
                return binary_points(body, n, off, xyz);
            }
            // PCL's binary_compressed: u32 compressed and uncompressed sizes, then LZF data of
            // the fields one after another (all points' field 0, then field 1, ...)
            let raw = decompress_pcd(body, n, off)?;
            // field i's block starts at n times the bytes of the fields before it
            let column = xyz.map(|(o, s)| (o * n, s));
            Ok((0..n)
                .map(|p| column.map(|(start, s)| s.read(&raw[start + p * s.size()..])))
                .collect())
        }
        other => Err(format!("unknown DATA {other:?}")),
    }
}

/// The uncompressed data of a `DATA binary_compressed` body for `n` points of `point_size`
/// bytes. LZF expands at most 88-fold (a 3-byte back-reference yields 264 bytes), so a header
/// claiming more than that of its compressed size is refused before anything is allocated.
fn decompress_pcd(body: &[u8], n: usize, point_size: usize) -> Result<Vec<u8>, String> {
    let word = |i: usize| -> Result<usize, String> {
        body.get(i..i + 4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
            .ok_or_else(|| "truncated: no compressed and uncompressed sizes after DATA".into())
    };
    let (packed, size) = (word(0)?, word(4)?);
    let expected = n.checked_mul(point_size).ok_or("too many points")?;
    if size != expected {
        return Err(format!(
            "binary_compressed: {size} uncompressed bytes, but POINTS and the fields make {expected}"
        ));
    }
    let data = body.get(8..8 + packed).ok_or_else(|| {
        format!(
            "truncated: {packed} compressed bytes announced, {} present",
            body.len().saturating_sub(8)
        )
    })?;
    if expected > 88 * packed + 64 {
        return Err(format!(
            "binary_compressed: {packed} compressed bytes cannot hold {expected}"
        ));
    }
    let mut raw = vec![0u8; expected];
    match lzf_rust::decompress(data, &mut raw) {
        Ok(w) if w == expected => Ok(raw),
        Ok(w) => Err(format!(
            "binary_compressed: the data holds {w} bytes, the header says {expected}"
        )),
        Err(e) => Err(format!("binary_compressed: corrupt LZF data ({e:?})")),
    }
}

fn text(bytes: &[u8]) -> Result<Vec<[f64; 3]>, String> {
    let text = std::str::from_utf8(bytes).map_err(|_| "not a text file".to_string())?;
    let mut out = Vec::new();
    let mut columns: Option<usize> = None;
    for (lineno, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') || line.starts_with("//") {
            continue;
        }
        let vals: Vec<&str> = line
            .split(|c: char| c == ',' || c.is_ascii_whitespace())
            .filter(|s| !s.is_empty())
            .collect();
        let nums: Option<Vec<f64>> = vals.iter().take(3).map(|v| parse_number(v)).collect();
        match nums {
            Some(v) if v.len() == 3 => {
                // every line has as many values as the first: a line missing one is a
                // shifted column, never a point at z = 0
                let c = *columns.get_or_insert(vals.len());
                if vals.len() != c {
                    return Err(format!(
                        "line {}: {} values where the first point's line has {c}",
                        lineno + 1,
                        vals.len()
                    ));
                }
                out.push([v[0], v[1], v[2]]);
            }
            // a header line (column names) may come first
            None if out.is_empty() && lineno == 0 => continue,
            Some(v) if v.len() < 3 => {
                return Err(format!(
                    "line {}: {line:?} has {} values; every point needs x y z",
                    lineno + 1,
                    v.len()
                ));
            }
            _ => return Err(format!("line {}: {line:?} is not x y z", lineno + 1)),
        }
        if out.len() > MAX_CLOUD_POINTS {
            return Err(format!("more than {MAX_CLOUD_POINTS} points"));
        }
    }
    Ok(out)
}

/// Writes `points` as a binary little-endian PLY of `float` x, y, z (what `scan` writes).
pub fn write_ply(points: &[[f64; 3]]) -> Vec<u8> {
    let mut out = format!(
        "ply\nformat binary_little_endian 1.0\ncomment written by safe-mra\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
        points.len()
    )
    .into_bytes();
    out.reserve(points.len() * 12);
    for p in points {
        for c in p {
            out.extend((*c as f32).to_le_bytes());
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("safe-mra-cloud-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    }

    const PTS: [[f64; 3]; 3] = [[1.0, 2.0, 3.0], [-0.5, 0.25, 4.0], [7.0, 8.0, -9.5]];

    fn binary_ply() -> Vec<u8> {
        let mut b = b"ply\nformat binary_little_endian 1.0\ncomment t\nelement vertex 3\nproperty float x\nproperty uchar red\nproperty float y\nproperty double z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n".to_vec();
        for p in PTS {
            b.extend((p[0] as f32).to_le_bytes());
            b.push(200);
            b.extend((p[1] as f32).to_le_bytes());
            b.extend(p[2].to_le_bytes());
        }
        b
    }

    #[test]
    fn every_format_reads_the_same_points() {
        let ascii_ply = "ply\nformat ascii 1.0\nelement camera 1\nproperty float k\nelement vertex 3\nproperty float z\nproperty float x\nproperty float y\nend_header\n0.5\n3 1 2\n4 -0.5 0.25\n-9.5 7 8\n";
        let ascii_pcd = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1 2 3 0\n-0.5 0.25 4 0\n7 8 -9.5 0\n";
        let mut bin_pcd = b"VERSION 0.7\nFIELDS intensity x y z\nSIZE 2 4 4 8\nTYPE U F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nDATA binary\n".to_vec();
        for p in PTS {
            bin_pcd.extend(7u16.to_le_bytes());
            bin_pcd.extend((p[0] as f32).to_le_bytes());
            bin_pcd.extend((p[1] as f32).to_le_bytes());
            bin_pcd.extend(p[2].to_le_bytes());
        }
        let csv = "x,y,z\n1,2,3\n-0.5,0.25,4\n7,8,-9.5\n";
        for (name, bytes) in [
            ("a.ply", ascii_ply.as_bytes().to_vec()),
            ("b.ply", binary_ply()),
            ("a.pcd", ascii_pcd.as_bytes().to_vec()),
            ("b.pcd", bin_pcd),
            ("c.csv", csv.as_bytes().to_vec()),
            ("d.xyz", b"1 2 3\n-0.5 0.25 4\n# c\n7 8 -9.5\n".to_vec()),
        ] {
            let p = read(&tmp(name, &bytes)).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(p, PTS, "{name}");
        }
        // what `scan` writes reads back (as f32)
        let p = read(&tmp("w.ply", &write_ply(&PTS))).unwrap();
        assert_eq!(p, PTS);
    }

    /// A PCL `binary_compressed` file of `PTS`: fields intensity (U2), x, y (F4), z (F8), each
    /// field's values for all points together, LZF-compressed.
    fn compressed_pcd() -> Vec<u8> {
        let mut raw = Vec::new();
        for _ in PTS {
            raw.extend(7u16.to_le_bytes());
        }
        for k in 0..2 {
            for p in PTS {
                raw.extend((p[k] as f32).to_le_bytes());
            }
        }
        for p in PTS {
            raw.extend(p[2].to_le_bytes());
        }
        let mut packed = vec![0u8; raw.len() * 2 + 16];
        let c = lzf_rust::compress(&raw, &mut packed).unwrap();
        let mut b = b"VERSION 0.7\nFIELDS intensity x y z\nSIZE 2 4 4 8\nTYPE U F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA binary_compressed\n".to_vec();
        b.extend((c as u32).to_le_bytes());
        b.extend((raw.len() as u32).to_le_bytes());
        b.extend(&packed[..c]);
        b
    }

    #[test]
    fn pcl_binary_compressed_reads_the_same_points() {
        assert_eq!(parse(&compressed_pcd(), "pcd").unwrap(), PTS);
        // a corrupted or truncated body, and sizes that disagree with the header
        let good = compressed_pcd();
        let at = good.len() - 10;
        let mut corrupt = good.clone();
        corrupt.truncate(at);
        let e = parse(&corrupt, "pcd").unwrap_err();
        assert!(e.contains("truncated"), "{e}");
        let header_end = good
            .windows(18)
            .position(|w| w == b"binary_compressed\n")
            .unwrap()
            + 18;
        let mut wrong_size = good.clone();
        wrong_size[header_end + 4] ^= 1;
        let e = parse(&wrong_size, "pcd").unwrap_err();
        assert!(e.contains("uncompressed"), "{e}");
        let mut bad_lzf = good.clone();
        bad_lzf[header_end + 8] = 0xff; // a back-reference before the start
        let e = parse(&bad_lzf, "pcd").unwrap_err();
        assert!(e.contains("binary_compressed"), "{e}");
    }

    #[test]
    fn bad_files_name_the_problem() {
        let mut truncated = binary_ply();
        truncated.truncate(truncated.len() - 5);
        let cases: Vec<(&str, Vec<u8>, &str)> = vec![
            ("t.ply", truncated, "truncated"),
            ("h.ply", b"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n".to_vec(), "end_header"),
            ("w.ply", b"plx\n".to_vec(), "not a PLY"),
            ("n.ply", b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 nan 2\n".to_vec(), "not finite"),
            ("y.ply", b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float z\nend_header\n1 2\n".to_vec(), "no `y`"),
            ("big.ply", b"ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n".to_vec(), "at most"),
            ("c.pcd", b"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA binary_compressed\n".to_vec(), "no compressed and uncompressed sizes"),
            ("n.xyz", b"1 2 3\n1 2 inf\n".to_vec(), "not finite"),
            ("e.xyz", b"".to_vec(), "no points"),
            ("f.las", b"x".to_vec(), ".las"),
        ];
        for (name, bytes, needle) in cases {
            let path = tmp(name, &bytes);
            let e = read(&path).unwrap_err();
            assert!(e.contains(needle) && e.contains(name), "{name}: {e}");
        }
    }

    /// Readers that read silently wrong: a line missing its z became a point at z = 0; a PLY
    /// header that counts fewer vertices than the data dropped the rest (obstacles lost); a
    /// second `element vertex` was misread. Each now refuses, naming the problem.
    #[test]
    fn short_lines_miscounted_headers_and_two_vertex_elements_are_refused() {
        let e = parse(b"1 2 3\n4 5\n7 8 9\n", "xyz").unwrap_err();
        assert!(e.contains("line 2") && e.contains("x y z"), "{e}");
        let e = parse(b"1 2 3 0.5\n4 5 6\n", "xyz").unwrap_err();
        assert!(e.contains("line 2") && e.contains("3 values"), "{e}");
        assert_eq!(parse(b"x,y,z\n1,2,3\n4,5,6\n", "csv").unwrap().len(), 2);
        let ascii = |count: usize, rows: usize| {
            let mut t = format!(
                "ply\nformat ascii 1.0\nelement vertex {count}\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
            );
            for i in 0..rows {
                t += &format!("{i} 0 1\n");
            }
            t
        };
        assert_eq!(parse(ascii(3, 3).as_bytes(), "ply").unwrap().len(), 3);
        let e = parse(ascii(2, 3).as_bytes(), "ply").unwrap_err();
        assert!(e.contains("counts the vertices wrong"), "{e}");
        let binary = |count: usize, rows: usize| {
            let mut b = format!("ply\nformat binary_little_endian 1.0\nelement vertex {count}\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n").into_bytes();
            for i in 0..rows {
                for c in [i as f32, 0.0, 1.0] {
                    b.extend(c.to_le_bytes());
                }
            }
            b.push(3);
            for k in 0..3i32 {
                b.extend(k.to_le_bytes());
            }
            b
        };
        assert_eq!(parse(&binary(4, 4), "ply").unwrap().len(), 4);
        let e = parse(&binary(3, 4), "ply").unwrap_err();
        assert!(e.contains("counts the vertices wrong"), "{e}");
        let two = ascii(1, 2).replace(
            "end_header",
            "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header",
        );
        assert!(
            parse(two.as_bytes(), "ply")
                .unwrap_err()
                .contains("two `element vertex`")
        );
        let pcd = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nPOINTS 1\nDATA ascii\n1 2 3\n4 5 6\n";
        assert!(
            parse(pcd.as_bytes(), "pcd")
                .unwrap_err()
                .contains("beyond the 1 points")
        );
        let mut bin = b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nPOINTS 1\nDATA binary\n".to_vec();
        bin.extend([0u8; 24]);
        assert!(
            parse(&bin, "pcd")
                .unwrap_err()
                .contains("beyond the 1 points")
        );
    }
}
