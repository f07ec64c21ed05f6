//! The paper's figures, drawn with plotters (pure Rust; the font ships in the crate's
//! `assets/`). Only with the `figures` feature: the control core never depends on drawing.
//! 2D scenes are drawn as they are; 3D scenes in a fixed oblique projection.
//!
//! - `scene_regions`: obstacles, regions (ellipse outlines) and transition states (Fig. 2, 6)
//!   (moving obstacles in `motion`: where they were at each of its snapshots, fainter, and at
//!   the end)
//! - `motion`: the arm along the way and the paths of the edge points (Fig. 3, 7)
//! - `barrier_distance`: each edge point's distance to the current safe set boundary (Fig. 5)

use crate::error::{Error, Result};
use crate::geometry::{Matrix, Vector, linalg::sym_eigen};
use crate::kinematics::{Config, Kinematics};
use crate::regions::Region;
use crate::route::Plan;
use crate::scenario::Problem;
use crate::sim::Trajectory;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../assets/DejaVuSans.ttf");
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// Legend entries for edge points at most: a robot of 42 points listed one by one ran the
/// legend off the plot, over the axis labels.
const LEGEND_POINTS: usize = 12;

/// The legend label of edge point `i` of `n`: each of the first ones, then one entry for the
/// rest (in the colour of the first of them); `None` for the points that entry stands for.
fn point_label(i: usize, n: usize) -> Option<String> {
    if n <= LEGEND_POINTS || i + 1 < LEGEND_POINTS {
        Some(format!("edge point {}", i + 1))
    } else if i + 1 == LEGEND_POINTS {
        Some(format!("edge points {} to {n}", i + 1))
    } else {
        None
    }
}

/// The colour of edge point `i`: the palette, then hues spaced by the golden angle, so every
/// edge point of a long arm has its own colour.
fn color(i: usize) -> RGBColor {
    if i < PALETTE.len() {
        return PALETTE[i];
    }
    let h = ((i - PALETTE.len()) as f64 * 0.618_033_988_75 + 0.13).fract() * 6.0;
    let (s, v) = (0.75, 0.8 - 0.25 * (((i / 8) % 2) as f64));
    let c = v * s;
    let x = c * (1.0 - (h % 2.0 - 1.0).abs());
    let (r, g, b) = match h as usize {
        0 => (c, x, 0.0),
        1 => (x, c, 0.0),
        2 => (0.0, c, x),
        3 => (0.0, x, c),
        4 => (x, 0.0, c),
        _ => (c, 0.0, x),
    };
    let m = v - c;
    let u8c = |f: f64| ((f + m) * 255.0).round().clamp(0.0, 255.0) as u8;
    RGBColor(u8c(r), u8c(g), u8c(b))
}

/// The view: identity in 2D, an oblique projection in 3D.
struct View<const D: usize> {
    p: [[f64; 3]; 2],
}

impl<const D: usize> View<D> {
    fn new() -> Self {
        if D == 2 {
            View {
                p: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            }
        } else {
            let (az, el) = (-50f64.to_radians(), 28f64.to_radians());
            View {
                p: [
                    [-az.sin(), az.cos(), 0.0],
                    [-el.sin() * az.cos(), -el.sin() * az.sin(), el.cos()],
                ],
            }
        }
    }

    /// Distance along the viewing direction (larger is farther from the viewer).
    fn depth(&self, x: &Vector<D>) -> f64 {
        if D == 2 {
            return 0.0;
        }
        // the view direction is the cross product of the two image axes (towards the scene)
        let (a, b) = (self.p[0], self.p[1]);
        let d = [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ];
        -(0..D.min(3)).map(|k| d[k] * x[k]).sum::<f64>()
    }

    fn proj(&self, x: &Vector<D>) -> (f64, f64) {
        let mut o = [0.0; 2];
        for (r, row) in self.p.iter().enumerate() {
            for k in 0..D {
                o[r] += row[k] * x[k];
            }
        }
        (o[0], o[1])
    }

    /// Outline of the projected ellipsoid `{x : (x-c)^T B (x-c) <= 1}`: the ellipse with shape
    /// `P B^{-1} P^T`.
    fn ellipse(&self, center: &Vector<D>, b: &Matrix<D>) -> Vec<(f64, f64)> {
        let binv = b.try_inverse().unwrap_or_else(Matrix::<D>::identity);
        let mut m = Matrix::<2>::zeros();
        for r in 0..2 {
            for s in 0..2 {
                let mut v = 0.0;
                for i in 0..D {
                    for j in 0..D {
                        v += self.p[r][i] * binv[(i, j)] * self.p[s][j];
                    }
                }
                m[(r, s)] = v;
            }
        }
        let (l, v) = sym_eigen(&m);
        let c = self.proj(center);
        (0..=96)
            .map(|k| {
                let t = std::f64::consts::TAU * k as f64 / 96.0;
                let (a, bb) = (
                    l[0].max(0.0).sqrt() * t.cos(),
                    l[1].max(0.0).sqrt() * t.sin(),
                );
                (
                    c.0 + v[(0, 0)] * a + v[(0, 1)] * bb,
                    c.1 + v[(1, 0)] * a + v[(1, 1)] * bb,
                )
            })
            .collect()
    }
}

/// Convex hull (monotone chain) of 2D points, counter-clockwise.
fn hull2(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: (f64, f64), a: (f64, f64), b: (f64, f64)| {
        (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
    };
    let mut h: Vec<(f64, f64)> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let it: Box<dyn Iterator<Item = &(f64, f64)>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in it {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], p) <= 0.0 {
                h.pop();
            }
            h.push(p);
        }
        h.pop();
    }
    h
}

struct Scene2<'a, const D: usize> {
    problem: &'a Problem<D>,
    name: &'a str,
    view: View<D>,
    bounds: ((f64, f64), (f64, f64)),
}

impl<'a, const D: usize> Scene2<'a, D> {
    fn new(problem: &'a Problem<D>, name: &'a str) -> Self {
        let view = View::<D>::new();
        let (lo, hi) = (problem.scene.lower, problem.scene.upper);
        let mut xs = Vec::new();
        for mask in 0..(1usize << D) {
            let c = Vector::<D>::from_fn(|k, _| if mask >> k & 1 == 1 { hi[k] } else { lo[k] });
            xs.push(view.proj(&c));
        }
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for (x, y) in xs {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let pad = 0.03 * (x1 - x0).max(y1 - y0);
        Scene2 {
            problem,
            name,
            view,
            bounds: ((x0 - pad, x1 + pad), (y0 - pad, y1 + pad)),
        }
    }

    fn size(&self) -> (u32, u32) {
        let ((x0, x1), (y0, y1)) = self.bounds;
        let w = 900.0;
        let h = (w * (y1 - y0) / (x1 - x0)).clamp(400.0, 1100.0);
        (w as u32 + 80, h as u32 + 60)
    }

    fn axis_labels(&self) -> (&'static str, &'static str) {
        if D == 2 {
            ("x [m]", "y [m]")
        } else {
            ("projected [m]", "projected height [m]")
        }
    }

    /// A white canvas with the title, labelled axes, the workspace and the obstacles.
    fn chart<'b, DB: DrawingBackend>(
        &self,
        root: &'b DrawingArea<DB, Shift>,
        title: &str,
    ) -> std::result::Result<Chart<'b, DB>, String> {
        root.fill(&WHITE).map_err(chart_err)?;
        let ((x0, x1), (y0, y1)) = self.bounds;
        let mut chart = ChartBuilder::on(root)
            .caption(title, ("sans-serif", 22))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(chart_err)?;
        let (xl, yl) = self.axis_labels();
        chart
            .configure_mesh()
            .x_desc(xl)
            .y_desc(yl)
            .disable_mesh()
            .draw()
            .map_err(chart_err)?;
        self.draw_scene(&mut chart)?;
        Ok(chart)
    }

    /// Obstacles (grey) and the workspace outline.
    fn draw_scene<DB: DrawingBackend>(
        &self,
        chart: &mut Chart<'_, DB>,
    ) -> std::result::Result<(), String> {
        let (lo, hi) = (self.problem.scene.lower, self.problem.scene.upper);
        // workspace wireframe (all box edges)
        for mask in 0..(1usize << D) {
            for k in 0..D {
                if mask >> k & 1 == 0 {
                    let a =
                        Vector::<D>::from_fn(|i, _| if mask >> i & 1 == 1 { hi[i] } else { lo[i] });
                    let mut b = a;
                    b[k] = hi[k];
                    chart
                        .draw_series(std::iter::once(PathElement::new(
                            vec![self.view.proj(&a), self.view.proj(&b)],
                            BLACK.mix(0.5),
                        )))
                        .map_err(|e| e.to_string())?;
                }
            }
        }
        let mut first = true;
        // painter's order: the farthest obstacle first (depth along the view direction)
        let mut order: Vec<usize> = (0..self.problem.scene.obstacles.len()).collect();
        let depth = |i: usize| {
            let ob = &self.problem.scene.obstacles[i];
            let c = ob.vertices.iter().fold(Vector::<D>::zeros(), |a, v| a + v)
                / ob.vertices.len() as f64;
            self.view.depth(&c)
        };
        order.sort_by(|&a, &b| depth(b).total_cmp(&depth(a)));
        for ob in order.iter().map(|&i| &self.problem.scene.obstacles[i]) {
            let poly = hull2(ob.vertices.iter().map(|v| self.view.proj(v)).collect());
            let s = chart
                .draw_series(std::iter::once(Polygon::new(
                    poly.clone(),
                    RGBColor(150, 150, 150)
                        .mix(if D == 2 { 0.9 } else { 0.55 })
                        .filled(),
                )))
                .map_err(|e| e.to_string())?;
            if first {
                s.label("obstacle").legend(|(x, y)| {
                    Rectangle::new(
                        [(x, y - 5), (x + 15, y + 5)],
                        RGBColor(150, 150, 150).filled(),
                    )
                });
                first = false;
            }
            let mut outline = poly;
            if let Some(f) = outline.first().copied() {
                outline.push(f);
            }
            chart
                .draw_series(std::iter::once(PathElement::new(
                    outline,
                    RGBColor(90, 90, 90),
                )))
                .map_err(|e| e.to_string())?;
        }
        Ok(())
    }

    /// The moving obstacles at time `t` (issue 24): magenta, `alpha` opaque; the first drawn
    /// with the legend's label when `label`.
    fn draw_moving<DB: DrawingBackend>(
        &self,
        chart: &mut Chart<'_, DB>,
        t: f64,
        alpha: f64,
        label: bool,
    ) -> std::result::Result<(), String> {
        let colour = RGBColor(192, 48, 96);
        let mut label = label;
        for ob in &self.problem.moving {
            let (a, b) = ob.core_at(t);
            // the silhouette: the projected hull of the core's corners (a box) or of points
            // around both ends of the axis, on directions spread over the sphere (a capsule)
            let mut pts = Vec::new();
            match ob.shape {
                crate::control::MovingShape::Box { .. } => {
                    for mask in 0..(1usize << D) {
                        let c = Vector::<D>::from_fn(
                            |k, _| if mask >> k & 1 == 1 { b[k] } else { a[k] },
                        );
                        pts.push(self.view.proj(&c));
                    }
                }
                crate::control::MovingShape::Capsule { radius, .. } => {
                    for end in [a, b] {
                        for k in 0..48 {
                            let (th, ph) = (k as f64 * 0.7, (k as f64 * 0.37).sin());
                            let d = Vector::<D>::from_fn(|i, _| match i {
                                0 => th.cos() * (1.0 - ph * ph).sqrt(),
                                1 => th.sin() * (1.0 - ph * ph).sqrt(),
                                _ => ph,
                            });
                            let d = if d.norm() > 0.0 { d / d.norm() } else { d };
                            pts.push(self.view.proj(&(end + d * radius)));
                        }
                    }
                }
            }
            let poly = hull2(pts);
            let s = chart
                .draw_series(std::iter::once(Polygon::new(
                    poly,
                    colour.mix(alpha).filled(),
                )))
                .map_err(|e| e.to_string())?;
            if label {
                s.label("moving obstacle").legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 15, y + 5)], colour.filled())
                });
                label = false;
            }
        }
        Ok(())
    }

    fn draw_arm<DB: DrawingBackend>(
        &self,
        chart: &mut Chart<'_, DB>,
        pts: &[Vector<D>],
        alpha: f64,
        size: u32,
    ) -> std::result::Result<(), String> {
        // the robot as its collision bodies' axes (a sphere body is its centre's dot)
        let line: Vec<_> = pts.iter().map(|p| self.view.proj(p)).collect();
        chart
            .draw_series(
                self.problem
                    .bodies
                    .iter()
                    .filter(|b| b.a != b.b && b.a < line.len() && b.b < line.len())
                    .map(|b| {
                        PathElement::new(
                            vec![line[b.a], line[b.b]],
                            RGBColor(40, 40, 200).mix(alpha).stroke_width(2),
                        )
                    }),
            )
            .map_err(|e| e.to_string())?;
        chart
            .draw_series(
                line.iter()
                    .enumerate()
                    .map(|(i, p)| Circle::new(*p, size, color(i).mix(alpha).filled())),
            )
            .map_err(|e| e.to_string())?;
        Ok(())
    }
}

type Chart<'b, DB> = ChartContext<
    'b,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The legend box, in the same style on every figure.
fn legend<'b, DB: DrawingBackend + 'b>(
    chart: &mut Chart<'b, DB>,
    pos: SeriesLabelPosition,
) -> std::result::Result<(), String> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(pos)
        .draw()
        .map_err(chart_err)
}

fn chart_err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

fn positions<const D: usize>(problem: &Problem<D>, q: &Config<D>) -> Vec<Vector<D>> {
    let mut p = vec![Vector::<D>::zeros(); Kinematics::<D>::edge_points(&problem.robot)];
    problem.robot.positions(q, &mut p);
    p
}

fn scene_regions<DB: DrawingBackend, const D: usize>(
    root: DrawingArea<DB, Shift>,
    s: &Scene2<'_, D>,
    regions: &[Region<D>],
    route: &[usize],
    waypoints: &[Config<D>],
    polytopes: bool,
) -> std::result::Result<(), String> {
    let mut chart = s.chart(
        &root,
        &format!("{}: obstacle-free regions and transition states", s.name),
    )?;
    if polytopes {
        // the safe sets in force are the route's polytopes
        for (k, &i) in route.iter().enumerate() {
            let poly = hull2(
                crate::geometry::Polytope::vertices(&regions[i].polytope)
                    .iter()
                    .map(|v| s.view.proj(v))
                    .collect(),
            );
            let col = RGBColor(220, 60, 160);
            let series = chart
                .draw_series(std::iter::once(Polygon::new(
                    poly.clone(),
                    col.mix(0.08).filled(),
                )))
                .map_err(chart_err)?;
            if k == 0 {
                series
                    .label("safe polytope on the route")
                    .legend(move |(x, y)| {
                        Rectangle::new([(x, y - 5), (x + 15, y + 5)], col.mix(0.3).filled())
                    });
            }
            let mut outline = poly;
            if let Some(f) = outline.first().copied() {
                outline.push(f);
            }
            chart
                .draw_series(std::iter::once(PathElement::new(outline, col.mix(0.6))))
                .map_err(chart_err)?;
        }
    }
    if D == 3 && !polytopes {
        // the route's ellipsoids as translucent solids, farthest first
        let mut order: Vec<usize> = route.to_vec();
        order.sort_by(|&a, &b| {
            s.view
                .depth(regions[b].ellipsoid.center())
                .total_cmp(&s.view.depth(regions[a].ellipsoid.center()))
        });
        for i in order {
            let r = &regions[i];
            chart
                .draw_series(std::iter::once(Polygon::new(
                    s.view.ellipse(r.ellipsoid.center(), r.ellipsoid.matrix()),
                    RGBColor(220, 60, 160).mix(0.07).filled(),
                )))
                .map_err(chart_err)?;
        }
    }
    for (i, r) in regions.iter().enumerate() {
        let on_route = route.contains(&i);
        let col = if on_route {
            RGBColor(220, 60, 160)
        } else {
            RGBColor(120, 160, 220)
        };
        let series = chart
            .draw_series(std::iter::once(PathElement::new(
                s.view.ellipse(r.ellipsoid.center(), r.ellipsoid.matrix()),
                col.stroke_width(if on_route { 2 } else { 1 }),
            )))
            .map_err(chart_err)?;
        if i == route.first().copied().unwrap_or(0) {
            series.label("region on the route").legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 15, y)], col.stroke_width(2))
            });
        } else if !on_route
            && !route.is_empty()
            && i == (0..regions.len())
                .find(|j| !route.contains(j))
                .unwrap_or(usize::MAX)
        {
            series
                .label("other region")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], col));
        }
    }
    s.draw_arm(&mut chart, &positions(s.problem, &s.problem.start), 1.0, 5)?;
    for w in waypoints {
        s.draw_arm(&mut chart, &positions(s.problem, w), 0.8, 4)?;
    }
    let n = Kinematics::<D>::edge_points(&s.problem.robot);
    for i in 0..n {
        let c = color(i);
        let Some(label) = point_label(i, n) else {
            continue;
        };
        chart
            .draw_series(std::iter::once(Circle::new(
                (f64::NAN, f64::NAN),
                0,
                c.filled(),
            )))
            .map_err(chart_err)?
            .label(label)
            .legend(move |(x, y)| Circle::new((x + 7, y), 4, c.filled()));
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
    root.present().map_err(chart_err)
}

fn motion<DB: DrawingBackend, const D: usize>(
    root: DrawingArea<DB, Shift>,
    s: &Scene2<'_, D>,
    traj: &Trajectory<D>,
) -> std::result::Result<(), String> {
    let mut chart = s.chart(
        &root,
        &format!("{}: safe motion and edge-point paths", s.name),
    )?;
    let n = traj.n_ep;
    let steps = traj.len();
    let snaps = 24.min(steps.max(1));
    for k in 0..snaps {
        let st = if snaps > 1 {
            k * (steps - 1) / (snaps - 1)
        } else {
            0
        };
        // the moving obstacles where they were at the arm's snapshots, fainter
        s.draw_moving(&mut chart, traj.t[st], 0.12, false)?;
        s.draw_arm(&mut chart, traj.points_at(st), 0.35, 3)?;
    }
    for i in 0..n {
        let path: Vec<_> = (0..steps)
            .map(|st| s.view.proj(&traj.points_at(st)[i]))
            .collect();
        let c = color(i);
        let series = chart
            .draw_series(std::iter::once(PathElement::new(path, c.stroke_width(2))))
            .map_err(chart_err)?;
        if let Some(label) = point_label(i, n) {
            series.label(label).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 15, y)], c.stroke_width(2))
            });
        }
    }
    if steps > 0 {
        s.draw_moving(&mut chart, traj.t[steps - 1], 0.6, true)?;
        s.draw_arm(&mut chart, traj.points_at(steps - 1), 1.0, 5)?;
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
    root.present().map_err(chart_err)
}

/// Columns of the distance plot's envelope (about one per pixel of the plot area).
pub const ENVELOPE_COLUMNS: usize = 900;

/// A curve thinned without losing its extremes: the samples are bucketed into `columns` equal
/// time columns and each column contributes its first, smallest, largest and last value in
/// time order, so the drawn line covers exactly the data's range in every column (a plain
/// stride would drop spikes and dips; the drawing never adds any).
pub fn envelope(
    t: &[f64],
    value: impl Fn(usize) -> f64,
    t0: f64,
    t1: f64,
    columns: usize,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let width = (t1 - t0).max(1e-12) / columns as f64;
    let mut s = 0;
    while s < t.len() {
        let col = ((t[s] - t0) / width).floor();
        let mut e = s;
        while e + 1 < t.len() && ((t[e + 1] - t0) / width).floor() == col {
            e += 1;
        }
        let (mut lo, mut hi) = (s, s);
        for k in s..=e {
            if value(k) < value(lo) {
                lo = k;
            }
            if value(k) > value(hi) {
                hi = k;
            }
        }
        let mut keep = vec![s, lo, hi, e];
        keep.sort_unstable();
        keep.dedup();
        out.extend(keep.into_iter().map(|k| (t[k], value(k))));
        s = e + 1;
    }
    out
}

fn barrier_distance<DB: DrawingBackend, const D: usize>(
    root: DrawingArea<DB, Shift>,
    name: &str,
    traj: &Trajectory<D>,
    width: u32,
) -> std::result::Result<(i32, i32), String> {
    root.fill(&WHITE).map_err(chart_err)?;
    let n = traj.n_ep;
    let tmax = traj.t.last().copied().unwrap_or(1.0).max(1e-6);
    let dmax_data = traj
        .distance
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let dmin_data = traj.distance.iter().copied().fold(f64::INFINITY, f64::min);
    let dmax = dmax_data.max(1e-3);
    let dmin = dmin_data.min(0.0);
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("{name}: distance of each edge point to the current safe-set boundary"),
            ("sans-serif", 20),
        )
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..tmax, (dmin - 0.05 * dmax)..(1.05 * dmax))
        .map_err(chart_err)?;
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc("distance to boundary [m]")
        .draw()
        .map_err(chart_err)?;
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (tmax, 0.0)],
            BLACK.stroke_width(1),
        )))
        .map_err(chart_err)?
        .label("boundary (0)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], BLACK));
    for i in 0..n {
        let c = color(i);
        let pts = envelope(
            &traj.t,
            |s| traj.distance[s * n + i],
            0.0,
            tmax,
            ENVELOPE_COLUMNS,
        );
        let series = chart
            .draw_series(LineSeries::new(pts, c.stroke_width(width)))
            .map_err(chart_err)?;
        if let Some(label) = point_label(i, n) {
            series.label(label).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 15, y)], c.stroke_width(2))
            });
        }
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight)?;
    // the pixel rows of the data's largest and smallest distance (for the raster test)
    let rows = (
        chart.backend_coord(&(0.0, dmax_data)).1,
        chart.backend_coord(&(0.0, dmin_data)).1,
    );
    root.present().map_err(chart_err)?;
    Ok(rows)
}

/// Writes every figure as SVG and PNG into `dir`.
pub fn write_all<const D: usize>(
    dir: &Path,
    problem: &Problem<D>,
    plan: &Plan<D>,
    traj: &Trajectory<D>,
) -> Result<Vec<String>> {
    register_font();
    let (regions, route, waypoints) = (&plan.regions, &plan.route, &plan.waypoints);
    let polytopes = plan.safe_set == crate::route::SafeSetKind::Polytope;
    let name = crate::report::display_name(&problem.name);
    let s = Scene2::new(problem, &name);
    let (w, h) = s.size();
    let mut written = Vec::new();
    let wrap = |r: std::result::Result<(), String>, f: &str| {
        r.map_err(|e| Error::invalid(f, format!("cannot draw: {e}")))
    };
    for ext in ["svg", "png"] {
        let f1 = dir.join(format!("scene_regions.{ext}"));
        let f2 = dir.join(format!("motion.{ext}"));
        let f3 = dir.join(format!("barrier_distance.{ext}"));
        // the same three drawings on either backend
        macro_rules! draw_all {
            ($backend:ident, $line_width:expr) => {{
                wrap(
                    scene_regions(
                        $backend::new(&f1, (w, h)).into_drawing_area(),
                        &s,
                        regions,
                        route,
                        waypoints,
                        polytopes,
                    ),
                    &f1.display().to_string(),
                )?;
                wrap(
                    motion($backend::new(&f2, (w, h)).into_drawing_area(), &s, traj),
                    &f2.display().to_string(),
                )?;
                wrap(
                    barrier_distance(
                        $backend::new(&f3, (1000, 500)).into_drawing_area(),
                        &name,
                        traj,
                        $line_width,
                    )
                    .map(|_| ()),
                    &f3.display().to_string(),
                )?;
            }};
        }
        // plotters' bitmap backend draws lines wider than a pixel with spikes at sharp turns
        // (they are not in the data): PNG curves are one pixel wide
        if ext == "svg" {
            draw_all!(SVGBackend, 2);
        } else {
            draw_all!(BitMapBackend, 1);
        }
        for f in [f1, f2, f3] {
            written.push(f.display().to_string());
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::Trajectory;

    /// Up to LEGEND_POINTS edge points one entry each; beyond, the first eleven and one entry
    /// for the rest, so a 42-point robot's legend fits.
    #[test]
    fn long_arms_get_a_legend_that_fits() {
        let labels = |n| (0..n).filter_map(|i| point_label(i, n)).collect::<Vec<_>>();
        assert_eq!(labels(12).len(), 12);
        assert_eq!(labels(12)[11], "edge point 12");
        let long = labels(42);
        assert_eq!(long.len(), LEGEND_POINTS);
        assert_eq!(long[10], "edge point 11");
        assert_eq!(long[11], "edge points 12 to 42");
    }

    #[test]
    fn the_envelope_keeps_every_extreme() {
        let t: Vec<f64> = (0..100_000).map(|k| k as f64 * 1e-3).collect();
        let v = |k: usize| {
            if k == 51_234 {
                5.0
            } else if k == 7_777 {
                -2.0
            } else {
                (k as f64 * 1e-3).sin()
            }
        };
        let e = envelope(&t, v, 0.0, 100.0, 900);
        assert!(e.len() <= 4 * 901);
        assert!(e.iter().any(|p| p.1 == 5.0) && e.iter().any(|p| p.1 == -2.0));
        assert!(e.windows(2).all(|w| w[0].0 <= w[1].0));
    }

    /// The PNG distance plot against its data: every pixel of the curve lies between the data's
    /// extremes (no spike the data does not have), and the extremes are drawn.
    #[test]
    fn the_rasterised_distance_curve_is_the_data() {
        register_font();
        let n = 40_000;
        let mut traj = Trajectory::<2>::new(1, 0, 2, 1 << 30);
        traj.n_ep = 1;
        for k in 0..n {
            let t = k as f64 * 0.01;
            // a smooth curve with a narrow dip and a narrow peak, and sharp turns
            let mut d = 0.3 + 0.1 * (t * 0.7).sin() + 0.05 * ((t * 9.0).sin()).signum();
            if k == 17_001 {
                d = 0.004;
            }
            if k == 9_999 {
                d = 0.61;
            }
            traj.t.push(t);
            traj.distance.push(d);
        }
        let (w, h) = (1000u32, 500u32);
        let mut buf = vec![0u8; (w * h * 3) as usize];
        let rows = {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            barrier_distance(root, "test", &traj, 1).unwrap()
        };
        let (top, bottom) = rows;
        let c = color(0);
        let mut curve_rows = Vec::new();
        for y in 0..h as i32 {
            for x in 0..w as i32 {
                let i = ((y as u32 * w + x as u32) * 3) as usize;
                if buf[i] == c.0 && buf[i + 1] == c.1 && buf[i + 2] == c.2 {
                    curve_rows.push((x, y));
                }
            }
        }
        // the legend's sample line is in the upper right corner: leave it out
        let plot: Vec<i32> = curve_rows
            .iter()
            .filter(|(x, y)| !(*x > 700 && *y < 150))
            .map(|p| p.1)
            .collect();
        assert!(!plot.is_empty());
        let (ymin, ymax) = (plot.iter().min().unwrap(), plot.iter().max().unwrap());
        assert!(
            *ymin >= top - 1,
            "the curve rises above the data's maximum: row {ymin} < {top}"
        );
        assert!(
            *ymax <= bottom + 1,
            "the curve falls below the data's minimum: row {ymax} > {bottom}"
        );
        assert!(
            (*ymin - top).abs() <= 1,
            "the peak is not drawn ({ymin} vs {top})"
        );
        assert!(
            (*ymax - bottom).abs() <= 1,
            "the dip is not drawn ({ymax} vs {bottom})"
        );
    }
}
