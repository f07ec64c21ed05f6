//! `safe-mra filter`: one MRA CBF-QP per JSON request.
//!
//! Input: one object, or an array of objects (read and answered one element at a time, so the
//! memory used does not grow with the array), or with `--stream` one object per line (JSON
//! lines), each answered on its own line and flushed at once. The filter's workspace is kept
//! from one request to the next while the robot stays the same, so a controller streaming its
//! states gets the warm start of a control loop. In a stream a bad line gets an error object
//! (`{"error": "..."}`) and the stream goes on; otherwise bad input stops with exit 2.

use crate::io::{CliError, CliResult};
use safe_mra::control::{FilterParams, FilterStatus, SafetyFilter};
use safe_mra::error::{Error, check_finite, check_len};
use safe_mra::geometry::{Ellipsoid, Matrix, Polytope, Vector};
use safe_mra::kinematics::{Config, Kinematics, Robot};
use safe_mra::scenario::RobotSpec;
use serde::de::{SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use std::io::{BufRead, BufReader, Read, Write};
use std::process::ExitCode;

/// One request. Deserialized straight from the text, so unknown and duplicate keys are errors.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Request {
    robot: RobotSpec,
    base: Vec<f64>,
    angles: Vec<f64>,
    #[serde(default)]
    ellipsoid: Option<EllipsoidSpec>,
    #[serde(default)]
    polytope: Option<PolytopeSpec>,
    nominal: Vec<f64>,
    #[serde(default = "one")]
    alpha: f64,
    #[serde(default)]
    weights: Option<Vec<f64>>,
    #[serde(default)]
    lower: Option<Vec<f64>>,
    #[serde(default)]
    upper: Option<Vec<f64>>,
    #[serde(default)]
    margin: f64,
}

fn one() -> f64 {
    1.0
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EllipsoidSpec {
    center: Vec<f64>,
    matrix: Vec<Vec<f64>>,
}

/// `{x : a x <= b}`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PolytopeSpec {
    a: Vec<Vec<f64>>,
    b: Vec<f64>,
}

/// One answer.
#[derive(Serialize)]
pub struct Response {
    u: Vec<f64>,
    status: &'static str,
    barrier: Vec<f64>,
    active: Vec<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    infeasible_constraint: Option<String>,
    /// `"stop"` when `u` is the safety-first fallback (every status but optimal).
    #[serde(skip_serializing_if = "Option::is_none")]
    fallback: Option<&'static str>,
}

/// Polytope safe sets in requests have at most this many faces.
const MAX_FACES: usize = 10_000;

/// Parses `center` and `matrix` into an ellipsoid of dimension `D`.
pub fn parse_ellipsoid<const D: usize>(
    center: &[f64],
    matrix: &[Vec<f64>],
    field: &str,
) -> Result<Ellipsoid<D>, Error> {
    // field names are formatted only for an error (this runs once per streamed line)
    let bad = |v: &[f64]| v.len() != D || v.iter().any(|x| !x.is_finite());
    if bad(center) {
        check_len(&format!("{field}.center"), center.len(), D)?;
        check_finite(&format!("{field}.center"), center)?;
    }
    if matrix.len() != D {
        check_len(&format!("{field}.matrix"), matrix.len(), D)?;
    }
    let mut m = Matrix::<D>::zeros();
    for (i, row) in matrix.iter().enumerate() {
        if bad(row) {
            check_len(&format!("{field}.matrix[{i}]"), row.len(), D)?;
            check_finite(&format!("{field}.matrix[{i}]"), row)?;
        }
        for j in 0..D {
            m[(i, j)] = row[j];
        }
    }
    Ellipsoid::new(Vector::<D>::from_column_slice(center), m).map_err(|e| e.within(field))
}

fn parse_polytope<const D: usize>(p: &PolytopeSpec) -> Result<Polytope<D>, Error> {
    if p.a.is_empty() || p.a.len() > MAX_FACES {
        return Err(Error::invalid(
            "polytope.a",
            format!("needs 1 to {MAX_FACES} faces, got {}", p.a.len()),
        ));
    }
    check_len("polytope.b", p.b.len(), p.a.len())?;
    check_finite("polytope.b", &p.b)?;
    let mut poly = Polytope::new();
    for (i, row) in p.a.iter().enumerate() {
        check_len(&format!("polytope.a[{i}]"), row.len(), D)?;
        check_finite(&format!("polytope.a[{i}]"), row)?;
        let a = Vector::<D>::from_column_slice(row);
        if a.norm() == 0.0 || !a.norm().is_finite() {
            return Err(Error::invalid(
                format!("polytope.a[{i}]"),
                "must be non-zero",
            ));
        }
        poly.push(a, p.b[i]);
    }
    Ok(poly)
}

/// A filter and the robot it was built for, kept between requests.
enum Cached {
    None,
    D2(RobotSpec, Robot<2>, Box<SafetyFilter<2>>),
    D3(RobotSpec, Robot<3>, Box<SafetyFilter<3>>),
}

/// Answers requests, keeping the filter's workspace while the robot does not change.
pub struct Server {
    cache: Cached,
}

impl Default for Server {
    fn default() -> Self {
        Server {
            cache: Cached::None,
        }
    }
}

impl Server {
    /// Answers one request (already deserialized).
    fn answer(&mut self, req: &Request) -> Result<Response, Error> {
        let dim = req.robot.natural_dimension().unwrap_or(req.base.len());
        match dim {
            2 => {
                if !matches!(&self.cache, Cached::D2(spec, ..) if *spec == req.robot) {
                    let r = req.robot.build::<2>()?;
                    let f = Box::new(SafetyFilter::new(&r));
                    self.cache = Cached::D2(req.robot.clone(), r, f);
                }
                let Cached::D2(_, r, f) = &mut self.cache else {
                    unreachable!("just built")
                };
                solve::<2>(req, r, f)
            }
            3 => {
                if !matches!(&self.cache, Cached::D3(spec, ..) if *spec == req.robot) {
                    let r = req.robot.build::<3>()?;
                    let f = Box::new(SafetyFilter::new(&r));
                    self.cache = Cached::D3(req.robot.clone(), r, f);
                }
                let Cached::D3(_, r, f) = &mut self.cache else {
                    unreachable!("just built")
                };
                solve::<3>(req, r, f)
            }
            d => Err(Error::invalid(
                "base",
                format!("a {d}D base; only 2D and 3D are supported"),
            )),
        }
    }

    /// Answers one request given as JSON text (an error names the field).
    pub fn answer_text(&mut self, text: &str) -> Result<Response, CliError> {
        let req: Request =
            serde_json::from_str(text).map_err(|e| CliError(format!("invalid request: {e}")))?;
        Ok(self.answer(&req)?)
    }
}

fn solve<const D: usize>(
    req: &Request,
    robot: &Robot<D>,
    filter: &mut SafetyFilter<D>,
) -> Result<Response, Error> {
    let m = robot.inputs();
    check_len("base", req.base.len(), D)?;
    check_finite("base", &req.base)?;
    check_len("angles", req.angles.len(), robot.joint_count())?;
    check_finite("angles", &req.angles)?;
    check_len("nominal", req.nominal.len(), m)?;
    check_finite("nominal", &req.nominal)?;
    let q = Config::new(
        Vector::<D>::from_column_slice(&req.base),
        req.angles.clone(),
    );
    let params = FilterParams {
        alpha: req.alpha,
        weights: req.weights.as_deref(),
        lower: req.lower.as_deref(),
        upper: req.upper.as_deref(),
        margin: req.margin,
    };
    let out = match (&req.ellipsoid, &req.polytope) {
        (Some(e), None) => {
            let ell = parse_ellipsoid::<D>(&e.center, &e.matrix, "ellipsoid")?;
            filter.filter(robot, &q, &ell, &req.nominal, &params)?
        }
        (None, Some(p)) => {
            let poly = parse_polytope::<D>(p)?;
            filter.filter(robot, &q, &poly, &req.nominal, &params)?
        }
        _ => {
            return Err(Error::invalid(
                "ellipsoid",
                "give exactly one safe set: `ellipsoid` or `polytope`",
            ));
        }
    };
    Ok(Response {
        u: out.u.to_vec(),
        status: out.status.name(),
        barrier: out.barrier.to_vec(),
        active: out.active.to_vec(),
        infeasible_constraint: match out.status {
            FilterStatus::Infeasible { constraint } => Some(constraint.to_string()),
            _ => None,
        },
        fallback: (out.status != FilterStatus::Optimal).then_some("stop"),
    })
}

fn write_json(out: &mut impl Write, v: &impl Serialize) -> CliResult<()> {
    serde_json::to_writer(&mut *out, v).map_err(|e| CliError(format!("<stdout>: {e}")))
}

/// Answers every element of a top-level array as it is parsed.
struct ArrayAnswers<'a, W: Write> {
    server: &'a mut Server,
    out: &'a mut W,
    name: &'a str,
}

impl<'de, W: Write> Visitor<'de> for ArrayAnswers<'_, W> {
    type Value = CliResult<()>;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("an array of filter requests")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let io = |e: std::io::Error| serde::de::Error::custom(format!("<stdout>: {e}"));
        self.out.write_all(b"[").map_err(io)?;
        let mut i = 0;
        loop {
            let req: Option<Request> = match seq.next_element() {
                Ok(r) => r,
                Err(e) => {
                    return Ok(Err(CliError(format!(
                        "{}: [{i}]: invalid request: {e}",
                        self.name
                    ))));
                }
            };
            let Some(req) = req else { break };
            let resp = match self.server.answer(&req) {
                Ok(r) => r,
                Err(e) => return Ok(Err(CliError(format!("{}: [{i}].{e}", self.name)))),
            };
            if i > 0 {
                self.out.write_all(b",").map_err(io)?;
            }
            if let Err(e) = write_json(self.out, &resp) {
                return Ok(Err(e));
            }
            i += 1;
        }
        self.out.write_all(b"]\n").map_err(io)?;
        Ok(Ok(()))
    }
}

/// The input, buffered (the stream looks into the buffer to decide when to flush).
type Input = BufReader<Box<dyn Read>>;

fn open(input: &str) -> CliResult<(Input, String)> {
    if input == "-" {
        Ok((
            BufReader::new(Box::new(std::io::stdin()) as Box<dyn Read>),
            "<stdin>".into(),
        ))
    } else {
        let f = std::fs::File::open(input)
            .map_err(|e| CliError(format!("{input}: cannot read: {e}")))?;
        Ok((
            BufReader::new(Box::new(f) as Box<dyn Read>),
            input.to_string(),
        ))
    }
}

/// Whether the first non-blank byte is `[`.
fn starts_with_array(r: &mut dyn BufRead) -> std::io::Result<bool> {
    loop {
        let buf = r.fill_buf()?;
        if buf.is_empty() {
            return Ok(false);
        }
        match buf.iter().position(|b| !b.is_ascii_whitespace()) {
            Some(i) => {
                let is = buf[i] == b'[';
                r.consume(i);
                return Ok(is);
            }
            None => {
                let n = buf.len();
                r.consume(n);
            }
        }
    }
}

/// Longest line a stream accepts (bytes): a request is small; this bounds memory.
const MAX_LINE: usize = 64 << 20;

fn stream(mut input: Input, name: &str) -> CliResult<ExitCode> {
    let mut server = Server::default();
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::with_capacity(1 << 16, stdout.lock());
    let mut line = Vec::new();
    // each answer is serialized here and written with one call
    let mut answer: Vec<u8> = Vec::with_capacity(4096);
    let io = |e: std::io::Error| CliError(format!("{name}: {e}"));
    let mut lineno = 0;
    loop {
        line.clear();
        let n = (&mut input)
            .take(MAX_LINE as u64 + 1)
            .read_until(b'\n', &mut line)
            .map_err(io)?;
        if n == 0 {
            break;
        }
        lineno += 1;
        let reply = if line.len() > MAX_LINE {
            // skip the rest of the overlong line
            let mut rest = Vec::new();
            while !line.ends_with(b"\n") {
                rest.clear();
                if (&mut input)
                    .take(MAX_LINE as u64)
                    .read_until(b'\n', &mut rest)
                    .map_err(io)?
                    == 0
                {
                    break;
                }
                line.clear();
                line.extend_from_slice(&rest);
            }
            Err(CliError(format!(
                "line {lineno}: longer than {MAX_LINE} bytes"
            )))
        } else {
            match std::str::from_utf8(&line) {
                Ok(text) if text.trim().is_empty() => continue,
                Ok(text) => server
                    .answer_text(text)
                    .map_err(|e| CliError(format!("line {lineno}: {e}"))),
                Err(e) => Err(CliError(format!("line {lineno}: not UTF-8 ({e})"))),
            }
        };
        answer.clear();
        match reply {
            Ok(r) => write_json(&mut answer, &r)?,
            Err(e) => write_json(&mut answer, &serde_json::json!({"error": e.0}))?,
        }
        answer.push(b'\n');
        out.write_all(&answer).map_err(io)?;
        // flushed before anything could block: unless the next request is already here whole
        // (a client that waits for this answer cannot have sent it), answers go out at once
        if !input.buffer().contains(&b'\n') {
            out.flush().map_err(io)?;
        }
    }
    Ok(ExitCode::SUCCESS)
}

pub fn run(input: &str, streaming: bool) -> CliResult<ExitCode> {
    let (mut reader, name) = open(input)?;
    if streaming {
        return stream(reader, &name);
    }
    let array = starts_with_array(&mut reader)
        .map_err(|e| CliError(format!("{name}: cannot read: {e}")))?;
    let mut server = Server::default();
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let mut de = serde_json::Deserializer::from_reader(reader);
    if array {
        let visitor = ArrayAnswers {
            server: &mut server,
            out: &mut out,
            name: &name,
        };
        de.deserialize_seq(visitor)
            .map_err(|e| CliError(format!("{name}: malformed JSON: {e}")))??;
    } else {
        let req = Request::deserialize(&mut de)
            .map_err(|e| CliError(format!("{name}: malformed JSON or invalid request: {e}")))?;
        let resp = server
            .answer(&req)
            .map_err(|e| CliError(format!("{name}: {e}")))?;
        write_json(&mut out, &resp)?;
        out.write_all(b"\n")
            .map_err(|e| CliError(format!("<stdout>: {e}")))?;
    }
    de.end()
        .map_err(|e| CliError(format!("{name}: trailing characters after the JSON: {e}")))?;
    out.flush()
        .map_err(|e| CliError(format!("<stdout>: {e}")))?;
    Ok(ExitCode::SUCCESS)
}
