//! `view.html`: one self-contained page per run that works offline, the interactive viewer of
//! the scene, the route's safe sets and the recorded motion. The page is the bundled viewer
//! (three.js and `viewer/src/main.js`, built by `viewer/`'s `npm run build` into
//! `assets/viewer.js`, committed) and the run's data as JSON in the page.
//!
//! The data: the workspace, the obstacles (boxes by their corners, other polytopes by their
//! vertices), the route's regions (polytope vertices; ellipsoids as `c + L u`, `|u| <= 1`),
//! the transition states' edge points, the collision bodies, and the trajectory decimated for
//! display to at most [`MAX_FRAMES`] frames (the data files keep every recorded step): time,
//! edge points, region, each edge point's signed distance to its safe set's boundary. Moving
//! obstacles (issue 24) come as their shape at time 0 (a capsule's axis and radius, a box's
//! corners) and their offset at each frame's time, so the page moves them with the robot.

use crate::geometry::Vector;
use crate::geometry::linalg::cholesky;
use crate::kinematics::Kinematics;
use crate::route::Plan;
use crate::scenario::Problem;
use crate::sim::Trajectory;
use serde_json::{Value, json};

/// Frames of the displayed trajectory at most.
pub const MAX_FRAMES: usize = 2000;

/// The bundled viewer script.
const SCRIPT: &str = include_str!("../assets/viewer.js");

fn xyz<const D: usize>(v: &Vector<D>) -> [f64; 3] {
    let mut o = [0.0; 3];
    for (k, c) in v.iter().enumerate().take(3) {
        o[k] = round(*c);
    }
    o
}

/// Six significant decimals of a metre are a micrometre: plenty for display, half the size.
fn round(v: f64) -> f64 {
    if v.is_finite() {
        (v * 1e6).round() / 1e6
    } else {
        0.0
    }
}

/// The data the page shows, as JSON.
pub fn data<const D: usize>(p: &Problem<D>, plan: &Plan<D>, traj: &Trajectory<D>) -> Value {
    let (mut boxes, mut hulls) = (Vec::new(), Vec::new());
    for ob in &p.scene.obstacles {
        if ob.is_box {
            let (lo, hi) = (xyz(&ob.lower), xyz(&ob.upper));
            boxes.push([lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]]);
        } else {
            hulls.push(ob.vertices.iter().map(xyz).collect::<Vec<_>>());
        }
    }
    let regions: Vec<Value> = plan
        .route
        .iter()
        .map(|&i| {
            let r = &plan.regions[i];
            let e = &r.ellipsoid;
            // E = {x : (x-c)^T B (x-c) <= 1} = {c + L u : |u| <= 1} with L L^T = B^-1
            let l = e
                .matrix()
                .try_inverse()
                .and_then(|inv| cholesky(&inv))
                .unwrap_or_else(nalgebra::SMatrix::<f64, D, D>::zeros);
            let mut shape = [[0.0; 3]; 3];
            for (r, row) in shape.iter_mut().enumerate().take(D) {
                for (c, v) in row.iter_mut().enumerate().take(D) {
                    *v = round(l[(r, c)]);
                }
            }
            json!({
                "vertices": r.polytope.vertices().iter().map(xyz).collect::<Vec<_>>(),
                "center": xyz(e.center()),
                "shape": shape,
            })
        })
        .collect();
    let mut pts = vec![Vector::<D>::zeros(); p.robot.edge_points()];
    let transitions: Vec<Vec<[f64; 3]>> = plan
        .waypoints
        .iter()
        .map(|q| {
            p.robot.positions(q, &mut pts);
            pts.iter().map(xyz).collect()
        })
        .collect();
    let n = traj.n_ep;
    let len = traj.len();
    let stride = len.div_ceil(MAX_FRAMES).max(1);
    let mut frames: Vec<usize> = (0..len).step_by(stride).collect();
    if len > 0 && frames.last() != Some(&(len - 1)) {
        frames.push(len - 1);
    }
    let t: Vec<f64> = frames.iter().map(|&s| round(traj.t[s])).collect();
    let points: Vec<Vec<[f64; 3]>> = frames
        .iter()
        .map(|&s| traj.points_at(s).iter().map(xyz).collect())
        .collect();
    let distance: Vec<Vec<f64>> = frames
        .iter()
        .map(|&s| {
            traj.distance[s * n..(s + 1) * n]
                .iter()
                .map(|v| round(*v))
                .collect()
        })
        .collect();
    let region: Vec<usize> = frames.iter().map(|&s| traj.region[s]).collect();
    let moving: Vec<Value> = p
        .moving
        .iter()
        .map(|ob| {
            let offsets: Vec<[f64; 3]> = frames
                .iter()
                .map(|&s| xyz(&ob.motion.offset(traj.t[s])))
                .collect();
            let (a, b) = ob.core_at(0.0);
            let kind = match ob.shape {
                crate::control::MovingShape::Capsule { .. } => "capsule",
                crate::control::MovingShape::Box { .. } => "box",
            };
            json!({
                "kind": kind,
                "a": xyz(&a),
                "b": xyz(&b),
                "radius": round(ob.radius()),
                "offsets": offsets,
            })
        })
        .collect();
    json!({
        "name": crate::report::display_name(&p.name),
        "dim": D,
        "lower": xyz(&p.scene.lower),
        "upper": xyz(&p.scene.upper),
        "boxes": boxes,
        "hulls": hulls,
        "regions": regions,
        "safe_set": plan.safe_set.name(),
        "transitions": transitions,
        "bodies": p.bodies.iter().map(|b| json!([b.a, b.b, round(b.radius)])).collect::<Vec<_>>(),
        "t": t,
        "points": points,
        "distance": distance,
        "region": region,
        "moving": moving,
    })
}

/// The whole page.
pub fn html<const D: usize>(p: &Problem<D>, plan: &Plan<D>, traj: &Trajectory<D>) -> String {
    // inside <script> only "</" could end the element early: JSON allows "<\/" for it
    let data = data(p, plan, traj).to_string().replace("</", "<\\/");
    let title = crate::report::display_name(&p.name)
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    let mut s = String::with_capacity(SCRIPT.len() + data.len() + 4096);
    s.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n");
    s.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>");
    s.push_str(&title);
    s.push_str(" - safe-mra viewer</title>\n<style>");
    s.push_str(STYLE);
    s.push_str("</style></head><body>\n");
    s.push_str(BODY);
    s.push_str("\n<script type=\"application/json\" id=\"data\">");
    s.push_str(&data);
    s.push_str("</script>\n<script>");
    s.push_str(SCRIPT);
    s.push_str("</script>\n</body></html>\n");
    s
}

const STYLE: &str = "html,body{margin:0;height:100%;font:13px system-ui,sans-serif;background:#fff;color:#222}\
#app{display:flex;flex-direction:column;height:100%}#view{flex:1 1 auto;min-height:200px;position:relative}\
#bar{display:flex;gap:10px;align-items:center;padding:6px 10px;border-top:1px solid #ddd;flex-wrap:wrap}\
#plot{height:150px;width:100%;display:block;border-top:1px solid #ddd}#slider{flex:1 1 200px}\
#title{position:absolute;left:10px;top:8px;background:rgba(255,255,255,.8);padding:2px 6px}\
#status{display:none}label{white-space:nowrap}";

const BODY: &str = "<div id=\"app\"><div id=\"view\"><div id=\"title\"></div></div>\
<div id=\"bar\"><button id=\"play\">pause</button><input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\">\
<span id=\"time\">t = 0.00 s</span>\
<label><input type=\"checkbox\" id=\"show-obstacles\" checked> obstacles</label>\
<label><input type=\"checkbox\" id=\"show-polytopes\"> polytopes</label>\
<label><input type=\"checkbox\" id=\"show-ellipsoids\" checked> ellipsoids</label>\
<label><input type=\"checkbox\" id=\"show-transitions\" checked> transition states</label>\
<label><input type=\"checkbox\" id=\"show-paths\" checked> paths</label>\
<button id=\"top\">top view</button></div>\
<canvas id=\"plot\"></canvas><div id=\"status\" data-frames=\"0\" data-errors=\"0\"></div></div>";

#[cfg(test)]
mod tests {
    #[test]
    fn the_page_is_self_contained_and_its_data_cannot_close_the_script() {
        let crate::scenario::Scenario::D2(p) = crate::scenario::builtin("maze2d").unwrap().unwrap()
        else {
            panic!()
        };
        let mut p = *p;
        p.name = "a</script><b>".into();
        let o = crate::pipeline::execute(&p, &mut |_, _| {}).unwrap();
        let page = super::html(&p, &o.plan, &o.trajectory);
        // exactly the two script elements close, and no external resource is loaded
        assert_eq!(page.matches("</script>").count(), 2);
        assert!(!page.contains("src=\"http") && !page.contains("href=\"http"));
        let start = page.find("id=\"data\">").unwrap() + 10;
        let end = start + page[start..].find("</script>").unwrap();
        let v: serde_json::Value = serde_json::from_str(&page[start..end]).unwrap();
        assert_eq!(v["dim"], 2);
        assert!(v["points"].as_array().unwrap().len() <= super::MAX_FRAMES + 1);
        assert_eq!(v["regions"].as_array().unwrap().len(), o.plan.route.len());
        assert!(v["name"].as_str().unwrap().contains("</script>"));
    }
}
