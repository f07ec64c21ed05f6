//! Mesh vertices for fitting collision bodies: binary and ASCII STL (`stl_io`) and COLLADA
//! (`.dae`, XML through `roxmltree`: every triangle mesh's positions, placed by the scene's
//! node transforms, in metres by the file's `<unit meter>`). Only the vertices matter (the
//! bodies cover their convex hull), so faces, normals and materials are ignored. COLLADA's
//! `up_axis` is ignored as ROS tools ignore it: robot meshes are authored in the link frame.

use nalgebra::{Matrix4, Rotation3, Unit, Vector3};
use std::path::Path;

/// Most vertices read from one file (bounds the memory a hostile mesh can take).
pub const MAX_MESH_VERTICES: usize = 5_000_000;

/// The vertices of the mesh at `path` (metres, in the mesh's frame).
pub fn vertices(path: &Path) -> Result<Vec<Vector3<f64>>, String> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let out = match ext.as_str() {
        "stl" => stl(path)?,
        "dae" => dae(path)?,
        other => {
            return Err(format!(
                "mesh {}: .{other} meshes are not supported (STL and COLLADA are); give [robot] radius to use plain capsules instead",
                path.display()
            ));
        }
    };
    if out.iter().any(|v| !v.iter().all(|c| c.is_finite())) {
        return Err(format!("mesh {}: a vertex is not finite", path.display()));
    }
    Ok(out)
}

fn stl(path: &Path) -> Result<Vec<Vector3<f64>>, String> {
    let mut f = std::fs::File::open(path).map_err(|e| format!("mesh {}: {e}", path.display()))?;
    let mesh = stl_io::read_stl(&mut f)
        .map_err(|e| format!("mesh {}: not a valid STL file: {e}", path.display()))?;
    if mesh.vertices.len() > MAX_MESH_VERTICES {
        return Err(format!(
            "mesh {}: more than {MAX_MESH_VERTICES} vertices",
            path.display()
        ));
    }
    Ok(mesh
        .vertices
        .iter()
        .map(|v| Vector3::new(v.0[0] as f64, v.0[1] as f64, v.0[2] as f64))
        .collect())
}

fn floats(text: &str, what: &str) -> Result<Vec<f64>, String> {
    text.split_ascii_whitespace()
        .map(|t| {
            t.parse::<f64>()
                .map_err(|_| format!("{what}: {t:?} is not a number"))
        })
        .collect()
}

/// The transform of one `<node>` element (its `matrix`, `translate`, `rotate`, `scale`
/// children in document order).
fn node_transform(node: roxmltree::Node<'_, '_>) -> Result<Matrix4<f64>, String> {
    let mut m = Matrix4::identity();
    for c in node.children().filter(|c| c.is_element()) {
        let vals = || floats(c.text().unwrap_or(""), c.tag_name().name());
        let t = match c.tag_name().name() {
            "matrix" => {
                let v = vals()?;
                if v.len() != 16 {
                    return Err("a <matrix> needs 16 numbers".into());
                }
                Matrix4::from_row_slice(&v)
            }
            "translate" => {
                let v = vals()?;
                if v.len() != 3 {
                    return Err("a <translate> needs 3 numbers".into());
                }
                Matrix4::new_translation(&Vector3::new(v[0], v[1], v[2]))
            }
            "rotate" => {
                let v = vals()?;
                if v.len() != 4 {
                    return Err("a <rotate> needs 4 numbers".into());
                }
                let axis = Vector3::new(v[0], v[1], v[2]);
                if axis.norm() == 0.0 {
                    Matrix4::identity()
                } else {
                    Rotation3::from_axis_angle(&Unit::new_normalize(axis), v[3].to_radians())
                        .to_homogeneous()
                }
            }
            "scale" => {
                let v = vals()?;
                if v.len() != 3 {
                    return Err("a <scale> needs 3 numbers".into());
                }
                Matrix4::new_nonuniform_scaling(&Vector3::new(v[0], v[1], v[2]))
            }
            _ => continue,
        };
        m *= t;
    }
    Ok(m)
}

fn dae(path: &Path) -> Result<Vec<Vector3<f64>>, String> {
    let text =
        std::fs::read_to_string(path).map_err(|e| format!("mesh {}: {e}", path.display()))?;
    let bad = |e: String| format!("mesh {}: not a valid COLLADA file: {e}", path.display());
    let doc = roxmltree::Document::parse(&text).map_err(|e| bad(e.to_string()))?;
    let root = doc.root_element();
    let unit = root
        .descendants()
        .find(|n| n.has_tag_name("unit"))
        .and_then(|n| n.attribute("meter"))
        .map(|m| {
            m.parse::<f64>()
                .map_err(|_| bad(format!("unit meter {m:?}")))
        })
        .transpose()?
        .unwrap_or(1.0);
    if !(unit > 0.0 && unit.is_finite()) {
        return Err(bad(format!("unit meter {unit}")));
    }
    // each geometry's positions
    let by_id = |id: &str| doc.descendants().find(|n| n.attribute("id") == Some(id));
    let mut geometry: std::collections::BTreeMap<&str, Vec<Vector3<f64>>> = Default::default();
    for g in root.descendants().filter(|n| n.has_tag_name("geometry")) {
        let Some(gid) = g.attribute("id") else {
            continue;
        };
        let mut pts = Vec::new();
        for v in g.descendants().filter(|n| n.has_tag_name("vertices")) {
            for input in v.children().filter(|n| n.has_tag_name("input")) {
                if input.attribute("semantic") != Some("POSITION") {
                    continue;
                }
                let src = input
                    .attribute("source")
                    .unwrap_or("")
                    .trim_start_matches('#');
                let arr = by_id(src)
                    .and_then(|s| s.descendants().find(|n| n.has_tag_name("float_array")))
                    .ok_or_else(|| bad(format!("positions {src:?} not found")))?;
                let v = floats(arr.text().unwrap_or(""), "float_array").map_err(bad)?;
                if v.len() % 3 != 0 {
                    return Err(bad(
                        "a position array's length is not a multiple of 3".into()
                    ));
                }
                if pts.len() + v.len() / 3 > MAX_MESH_VERTICES {
                    return Err(bad(format!("more than {MAX_MESH_VERTICES} vertices")));
                }
                pts.extend(v.chunks(3).map(|c| Vector3::new(c[0], c[1], c[2])));
            }
        }
        geometry.insert(gid, pts);
    }
    // placed by the visual scene's nodes; without a scene, as they are
    let mut out = Vec::new();
    let scenes: Vec<_> = root
        .descendants()
        .filter(|n| n.has_tag_name("visual_scene"))
        .collect();
    let mut placed = false;
    fn walk<'a>(
        n: roxmltree::Node<'a, 'a>,
        m: Matrix4<f64>,
        geometry: &std::collections::BTreeMap<&str, Vec<Vector3<f64>>>,
        out: &mut Vec<Vector3<f64>>,
        placed: &mut bool,
        depth: usize,
    ) -> Result<(), String> {
        if depth > 1000 {
            return Err("nodes nested too deep".into());
        }
        for c in n.children().filter(|c| c.is_element()) {
            match c.tag_name().name() {
                "node" => {
                    let t = m * node_transform(c)?;
                    walk(c, t, geometry, out, placed, depth + 1)?;
                }
                "instance_geometry" => {
                    let url = c.attribute("url").unwrap_or("").trim_start_matches('#');
                    if let Some(pts) = geometry.get(url) {
                        *placed = true;
                        if out.len() + pts.len() > MAX_MESH_VERTICES {
                            return Err(format!("more than {MAX_MESH_VERTICES} vertices"));
                        }
                        out.extend(pts.iter().map(|p| (m * p.push(1.0)).xyz()));
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }
    for s in scenes {
        walk(s, Matrix4::identity(), &geometry, &mut out, &mut placed, 0).map_err(bad)?;
    }
    if !placed {
        out = geometry.into_values().flatten().collect();
    }
    if out.is_empty() {
        return Err(bad("no mesh positions".into()));
    }
    Ok(out.into_iter().map(|p| p * unit).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collada_nodes_and_units_place_the_vertices() {
        let dir = std::env::temp_dir().join(format!("safe-mra-dae-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("t.dae");
        std::fs::write(
            &p,
            r##"<?xml version="1.0"?><COLLADA><asset><unit meter="0.01"/></asset>
<library_geometries><geometry id="g"><mesh><source id="pos"><float_array id="pa" count="6">1 0 0 0 2 0</float_array></source>
<vertices id="v"><input semantic="POSITION" source="#pos"/></vertices></mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node><translate>0 0 5</translate><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes></COLLADA>"##,
        )
        .unwrap();
        let v = vertices(&p).unwrap();
        assert_eq!(v.len(), 2);
        assert!((v[0] - Vector3::new(0.01, 0.0, 0.05)).norm() < 1e-12);
        assert!((v[1] - Vector3::new(0.0, 0.02, 0.05)).norm() < 1e-12);
        std::fs::write(&p, "<COLLADA><bad").unwrap();
        assert!(vertices(&p).unwrap_err().contains("not a valid COLLADA"));
        std::fs::write(dir.join("m.obj"), "v 0 0 0").unwrap();
        assert!(
            vertices(&dir.join("m.obj"))
                .unwrap_err()
                .contains("give [robot] radius")
        );
        std::fs::remove_dir_all(&dir).ok();
    }
}
