//! Mesh vertices for fitting collision bodies: binary and ASCII STL (`stl_io`), Wavefront OBJ
//! (`tobj`) and COLLADA (`.dae`, XML through `roxmltree`). Only the vertices the faces use
//! matter (the bodies cover their convex hull), so normals and materials are ignored. Every
//! file is read through [`input`] (a regular file, size-capped; XML depth-checked).
//!
//! # COLLADA
//! As the 1.4/1.5 spec says, not a subset silently: the scene is `<scene><instance_visual_scene>`
//! (else every `<visual_scene>`; a file without any gives its geometry as it is); a `<node>`'s
//! `<matrix>`, `<translate>`, `<rotate>` and `<scale>` compose in document order;
//! `<instance_node>` places a node of `<library_nodes>` (or any node by id) with the current
//! transform; `<instance_geometry>` places a `<geometry>`'s `<mesh>` positions (through the
//! `<source>`'s `<accessor>` count, stride and offset). `<unit meter>` applies to its `<asset>`'s
//! parent element and everything inside it unless a nearer `<asset>` overrides it: positions are
//! scaled by their geometry's unit, translations by their node's. Anything that would place
//! geometry this reader cannot (`<instance_controller>`, `<lookat>`, `<skew>`, `<convex_mesh>`,
//! `<spline>`, `<brep>`, a URL into another file, a reference to nothing, a node cycle) is an
//! error naming it, never silently dropped: a dropped side arm is a body the checker never sees.
//! COLLADA's `up_axis` is ignored as ROS tools ignore it: robot meshes are authored in the link
//! frame.

use crate::input::{self, Kind};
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
    if !matches!(ext.as_str(), "stl" | "dae" | "obj") {
        return Err(format!(
            "mesh {}: .{ext} meshes are not supported (STL, OBJ and COLLADA are); give [robot] radius to use plain capsules instead",
            path.display()
        ));
    }
    let bytes =
        input::read_bytes(path, Kind::Mesh).map_err(|e| format!("mesh {}: {e}", path.display()))?;
    parse(&bytes, &ext).map_err(|e| format!("mesh {}: {e}", path.display()))
}

/// The vertices of a mesh file's contents; `format` is its extension (`stl`, `obj`, `dae`).
/// Every vertex is finite and there is at least one.
pub fn parse(bytes: &[u8], format: &str) -> Result<Vec<Vector3<f64>>, String> {
    let out = match format {
        "stl" => stl(bytes)?,
        "obj" => obj(bytes)?,
        "dae" => {
            let text = std::str::from_utf8(bytes)
                .map_err(|_| "not a valid COLLADA file: not UTF-8 text".to_string())?;
            dae(text).map_err(|e| format!("not a valid COLLADA file: {e}"))?
        }
        other => return Err(format!(".{other} meshes are not supported")),
    };
    if out.iter().any(|v| !v.iter().all(|c| c.is_finite())) {
        return Err("a vertex is not finite".into());
    }
    if out.is_empty() {
        return Err("the mesh has no vertices".into());
    }
    Ok(out)
}

fn stl(bytes: &[u8]) -> Result<Vec<Vector3<f64>>, String> {
    // a binary STL states its triangle count: check it against the size before the reader
    // allocates for it
    if bytes.len() >= 84 && !bytes.starts_with(b"solid") {
        let n = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as u64;
        if 84 + 50 * n != bytes.len() as u64 {
            return Err(format!(
                "not a valid STL file: the header counts {n} triangles ({} bytes) but the file has {} bytes",
                84 + 50 * n,
                bytes.len()
            ));
        }
    }
    let mesh = stl_io::read_stl(&mut std::io::Cursor::new(bytes))
        .map_err(|e| format!("not a valid STL file: {e}"))?;
    if mesh.vertices.len() > MAX_MESH_VERTICES {
        return Err(format!("more than {MAX_MESH_VERTICES} vertices"));
    }
    Ok(mesh
        .vertices
        .iter()
        .map(|v| Vector3::new(v.0[0] as f64, v.0[1] as f64, v.0[2] as f64))
        .collect())
}

/// Every vertex a face, line or point of the OBJ file uses (its materials are not read).
fn obj(bytes: &[u8]) -> Result<Vec<Vector3<f64>>, String> {
    let opts = tobj::LoadOptions {
        single_index: false,
        triangulate: false,
        ignore_points: false,
        ignore_lines: false,
    };
    let (models, _) = tobj::load_obj_buf(&mut std::io::Cursor::new(bytes), &opts, |_| {
        Ok(Default::default())
    })
    .map_err(|e| format!("not a valid OBJ file: {e}"))?;
    let count: usize = models.iter().map(|m| m.mesh.positions.len() / 3).sum();
    if count > MAX_MESH_VERTICES {
        return Err(format!("more than {MAX_MESH_VERTICES} vertices"));
    }
    let mut out = Vec::with_capacity(count);
    for m in &models {
        out.extend(
            m.mesh
                .positions
                .chunks_exact(3)
                .map(|c| Vector3::new(c[0] as f64, c[1] as f64, c[2] as f64)),
        );
    }
    Ok(out)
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
/// children in document order), translations in metres by the node's unit.
fn node_transform(node: roxmltree::Node<'_, '_>) -> Result<Matrix4<f64>, String> {
    let unit = unit_at(node)?;
    let mut m = Matrix4::identity();
    for c in node.children().filter(|c| c.is_element()) {
        let vals = || floats(c.text().unwrap_or(""), c.tag_name().name());
        let t = match c.tag_name().name() {
            "matrix" => {
                let v = vals()?;
                if v.len() != 16 {
                    return Err("a <matrix> needs 16 numbers".into());
                }
                let mut t = Matrix4::from_row_slice(&v);
                for r in 0..3 {
                    t[(r, 3)] *= unit;
                }
                t
            }
            "translate" => {
                let v = vals()?;
                if v.len() != 3 {
                    return Err("a <translate> needs 3 numbers".into());
                }
                Matrix4::new_translation(&(Vector3::new(v[0], v[1], v[2]) * unit))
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
            other @ ("lookat" | "skew") => {
                return Err(format!("a node's <{other}> transform is not supported"));
            }
            _ => continue,
        };
        if !t.iter().all(|v| v.is_finite()) {
            return Err(format!("a node's <{}> is not finite", c.tag_name().name()));
        }
        m *= t;
    }
    Ok(m)
}

type XNode<'a> = roxmltree::Node<'a, 'a>;

/// The `<unit meter>` in force at `n`: that of the nearest `<asset>` child of `n` or of one of
/// its ancestors (1 = metres when there is none).
fn unit_at(n: XNode<'_>) -> Result<f64, String> {
    for a in n.ancestors() {
        let unit = a
            .children()
            .filter(|c| c.has_tag_name("asset"))
            .flat_map(|c| c.children())
            .find(|c| c.has_tag_name("unit"));
        if let Some(u) = unit {
            let m = u.attribute("meter").unwrap_or("1");
            let v: f64 = m.parse().map_err(|_| format!("<unit meter={m:?}>"))?;
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("<unit meter={m:?}> must be a positive number"));
            }
            return Ok(v);
        }
    }
    Ok(1.0)
}

/// The element a local URL (`#id`) names; a URL into another file is an error.
fn by_url<'a>(
    doc: &'a roxmltree::Document<'a>,
    url: &str,
    what: &str,
) -> Result<XNode<'a>, String> {
    let Some(id) = url.strip_prefix('#') else {
        return Err(format!(
            "<{what} url={url:?}>: references into other files are not supported"
        ));
    };
    doc.descendants()
        .find(|n| n.attribute("id") == Some(id))
        .ok_or_else(|| format!("<{what} url={url:?}>: nothing in the file has id {id:?}"))
}

/// The positions of one `<geometry>` (metres, in its own frame).
fn geometry_positions<'a>(
    doc: &'a roxmltree::Document<'a>,
    g: XNode<'a>,
) -> Result<Vec<Vector3<f64>>, String> {
    let gid = g.attribute("id").unwrap_or("");
    let Some(mesh) = g.children().find(|c| {
        c.is_element() && c.tag_name().name() != "asset" && c.tag_name().name() != "extra"
    }) else {
        return Err(format!("geometry {gid:?} has no content"));
    };
    if mesh.tag_name().name() != "mesh" {
        return Err(format!(
            "geometry {gid:?} is a <{}>; only <mesh> geometry is supported",
            mesh.tag_name().name()
        ));
    }
    let unit = unit_at(g)?;
    let mut pts = Vec::new();
    for v in mesh.children().filter(|n| n.has_tag_name("vertices")) {
        let start = pts.len();
        for input in v.children().filter(|n| n.has_tag_name("input")) {
            if input.attribute("semantic") != Some("POSITION") {
                continue;
            }
            let url = input.attribute("source").unwrap_or("");
            let src = by_url(doc, url, "input source")?;
            let arr = src
                .children()
                .find(|n| n.has_tag_name("float_array"))
                .ok_or_else(|| format!("positions {url:?} have no <float_array>"))?;
            let v = floats(arr.text().unwrap_or(""), "float_array")?;
            let acc = src.descendants().find(|n| n.has_tag_name("accessor"));
            let num = |a: Option<&str>, default: usize| -> Result<usize, String> {
                a.map_or(Ok(default), |s| {
                    s.parse()
                        .map_err(|_| format!("positions {url:?}: accessor value {s:?}"))
                })
            };
            let stride = num(acc.and_then(|a| a.attribute("stride")), 3)?;
            let offset = num(acc.and_then(|a| a.attribute("offset")), 0)?;
            let count = num(
                acc.and_then(|a| a.attribute("count")),
                v.len() / stride.max(1),
            )?;
            if stride < 3 {
                return Err(format!("positions {url:?}: accessor stride {stride} < 3"));
            }
            let needed = count
                .checked_mul(stride)
                .and_then(|n| n.checked_add(offset))
                .filter(|&n| count == 0 || n - stride + 3 <= v.len());
            if needed.is_none() {
                return Err(format!(
                    "positions {url:?}: the accessor reads {count} points of stride {stride} from offset {offset}, past the {} numbers of the array",
                    v.len()
                ));
            }
            if pts.len() + count > MAX_MESH_VERTICES {
                return Err(format!("more than {MAX_MESH_VERTICES} vertices"));
            }
            pts.extend((0..count).map(|i| {
                let s = offset + i * stride;
                Vector3::new(v[s], v[s + 1], v[s + 2]) * unit
            }));
        }
        if let Some(used) = used_vertices(mesh, v, pts.len() - start)? {
            let mut i = 0;
            pts.retain(|_| {
                let keep = i < start || used[i - start];
                i += 1;
                keep
            });
        }
    }
    Ok(pts)
}

/// The primitives of a `<mesh>` that index its `<vertices>`.
const PRIMITIVES: [&str; 7] = [
    "triangles",
    "polylist",
    "polygons",
    "tristrips",
    "trifans",
    "lines",
    "linestrips",
];

/// Which of the `n` points of `<vertices>` element `v` the mesh's primitives (`<triangles>`,
/// `<polylist>`, ...) use through their `VERTEX` input, read from every `<p>` (and a polygon's
/// hole `<h>`) at that input's offset. A position array may hold more points than the
/// primitives use: the TIAGo's three torso collision meshes share one array of 154 points, each
/// using its own 16-74 of them, and taking them all made the three bodies one box's size. `None`
/// when no primitive indexes `v` (a mesh of positions only: every point counts). An index past
/// the points or not a number is an error.
fn used_vertices(mesh: XNode<'_>, v: XNode<'_>, n: usize) -> Result<Option<Vec<bool>>, String> {
    let vid = v.attribute("id").unwrap_or("");
    let mut used: Option<Vec<bool>> = None;
    for prim in mesh
        .children()
        .filter(|c| c.is_element() && PRIMITIVES.contains(&c.tag_name().name()))
    {
        let name = prim.tag_name().name();
        let inputs: Vec<XNode<'_>> = prim
            .children()
            .filter(|c| c.has_tag_name("input"))
            .collect();
        let offset_of = |i: &XNode<'_>| -> Result<usize, String> {
            let o = i.attribute("offset").unwrap_or("0");
            o.parse()
                .map_err(|_| format!("<{name}>: input offset {o:?} is not a count"))
        };
        let mut stride = 1usize;
        for i in &inputs {
            let past = offset_of(i)?
                .checked_add(1)
                .ok_or_else(|| format!("<{name}>: an input offset is out of range"))?;
            stride = stride.max(past);
        }
        let Some(vertex) = inputs
            .iter()
            .find(|i| i.attribute("semantic") == Some("VERTEX"))
        else {
            continue;
        };
        if vertex.attribute("source").and_then(|s| s.strip_prefix('#')) != Some(vid) {
            continue;
        }
        let at = offset_of(vertex)?;
        let marks = used.get_or_insert_with(|| vec![false; n]);
        for list in prim
            .descendants()
            .filter(|c| c.has_tag_name("p") || c.has_tag_name("h"))
        {
            for (k, t) in list
                .text()
                .unwrap_or("")
                .split_ascii_whitespace()
                .enumerate()
            {
                if k % stride != at {
                    continue;
                }
                let idx: usize = t
                    .parse()
                    .map_err(|_| format!("<{name}> <p>: {t:?} is not an index"))?;
                *marks.get_mut(idx).ok_or_else(|| {
                    format!("<{name}> <p>: index {idx} is past the {n} points of vertices {vid:?}")
                })? = true;
            }
        }
    }
    Ok(used)
}

/// Walks the children of a scene node (or visual scene) `n` under transform `m`, placing
/// every instanced geometry's positions into `out`.
fn place<'a>(
    doc: &'a roxmltree::Document<'a>,
    n: XNode<'a>,
    m: Matrix4<f64>,
    out: &mut Vec<Vector3<f64>>,
    depth: usize,
) -> Result<(), String> {
    if depth > crate::input::MAX_XML_DEPTH {
        return Err("nodes are instanced more than 256 deep (a cycle of <instance_node>?)".into());
    }
    for c in n.children().filter(|c| c.is_element()) {
        match c.tag_name().name() {
            "node" => {
                let t = m * node_transform(c)?;
                place(doc, c, t, out, depth + 1)?;
            }
            "instance_node" => {
                let url = c.attribute("url").unwrap_or("");
                let target = by_url(doc, url, "instance_node")?;
                if !target.has_tag_name("node") {
                    return Err(format!(
                        "<instance_node url={url:?}> does not name a <node>"
                    ));
                }
                let t = m * node_transform(target)?;
                place(doc, target, t, out, depth + 1)?;
            }
            "instance_geometry" => {
                let url = c.attribute("url").unwrap_or("");
                let g = by_url(doc, url, "instance_geometry")?;
                if !g.has_tag_name("geometry") {
                    return Err(format!(
                        "<instance_geometry url={url:?}> does not name a <geometry>"
                    ));
                }
                let pts = geometry_positions(doc, g)?;
                if out.len() + pts.len() > MAX_MESH_VERTICES {
                    return Err(format!("more than {MAX_MESH_VERTICES} vertices"));
                }
                out.extend(pts.iter().map(|p| (m * p.push(1.0)).xyz()));
            }
            other @ ("instance_controller" | "instance_physics_model") => {
                return Err(format!(
                    "<{other}> is not supported (skinned or physics geometry); export the mesh as plain geometry"
                ));
            }
            _ => {}
        }
    }
    Ok(())
}

fn dae(text: &str) -> Result<Vec<Vector3<f64>>, String> {
    input::check_xml_depth(text, input::MAX_XML_DEPTH)?;
    let doc = roxmltree::Document::parse(text).map_err(|e| e.to_string())?;
    let root = doc.root_element();
    // the scene: <scene><instance_visual_scene>, else every visual scene
    let chosen = root
        .children()
        .filter(|n| n.has_tag_name("scene"))
        .flat_map(|n| n.children())
        .find(|n| n.has_tag_name("instance_visual_scene"));
    let scenes: Vec<XNode<'_>> = match chosen {
        Some(i) => vec![by_url(
            &doc,
            i.attribute("url").unwrap_or(""),
            "instance_visual_scene",
        )?],
        None => root
            .descendants()
            .filter(|n| n.has_tag_name("visual_scene"))
            .collect(),
    };
    let mut out = Vec::new();
    if scenes.is_empty() {
        // no scene: every geometry as it is
        for g in root.descendants().filter(|n| n.has_tag_name("geometry")) {
            let pts = geometry_positions(&doc, g)?;
            if out.len() + pts.len() > MAX_MESH_VERTICES {
                return Err(format!("more than {MAX_MESH_VERTICES} vertices"));
            }
            out.extend(pts);
        }
    } else {
        for s in scenes {
            place(&doc, s, Matrix4::identity(), &mut out, 0)?;
        }
    }
    if out.is_empty() {
        return Err("no mesh positions".into());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dae_doc(body: &str) -> String {
        format!(
            r##"<?xml version="1.0"?><COLLADA><asset><unit meter="0.01"/></asset>
<library_geometries><geometry id="g"><mesh><source id="pos"><float_array id="pa" count="6">1 0 0 0 2 0</float_array>
<technique_common><accessor source="#pa" count="2" stride="3"/></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#pos"/></vertices></mesh></geometry></library_geometries>
{body}</COLLADA>"##
        )
    }

    fn near(a: &Vector3<f64>, b: [f64; 3]) -> bool {
        (a - Vector3::from(b)).norm() < 1e-12
    }

    #[test]
    fn collada_nodes_and_units_place_the_vertices() {
        let v = parse(
            dae_doc(r##"<library_visual_scenes><visual_scene id="s"><node><translate>0 0 5</translate><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>"##).as_bytes(),
            "dae",
        )
        .unwrap();
        assert_eq!(v.len(), 2);
        assert!(near(&v[0], [0.01, 0.0, 0.05]) && near(&v[1], [0.0, 0.02, 0.05]));
        assert!(
            parse(b"<COLLADA><bad", "dae")
                .unwrap_err()
                .contains("not a valid COLLADA")
        );
    }

    /// The side-arm case: geometry placed only through `<instance_node>` of `<library_nodes>`
    /// (once dropped silently, so a run reported 0 collisions while the real arm cut into a
    /// counter). Every instance is placed with its own transform.
    #[test]
    fn collada_instance_node_places_library_nodes_with_their_transforms() {
        let v = parse(
            dae_doc(r##"<library_nodes><node id="arm"><translate>100 0 0</translate><instance_geometry url="#g"/></node></library_nodes>
<library_visual_scenes><visual_scene id="s"><node><instance_geometry url="#g"/></node>
<node><rotate>0 0 1 90</rotate><instance_node url="#arm"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>"##).as_bytes(),
            "dae",
        )
        .unwrap();
        assert_eq!(v.len(), 4, "{v:?}");
        // the instanced arm: 100 cm along x, then turned 90 degrees about z
        assert!(near(&v[2], [0.0, 1.01, 0.0]), "{:?}", v[2]);
        assert!(near(&v[3], [-0.02, 1.0, 0.0]), "{:?}", v[3]);
    }

    /// A position array with more points than the faces use (the TIAGo's torso meshes share
    /// one array): only the points a `<triangles>` or `<polylist>` indexes are the shape, at
    /// the `VERTEX` input's offset; an index past the array is an error.
    #[test]
    fn collada_points_no_face_uses_are_not_the_shape() {
        let doc = |prims: &str| {
            format!(
                r##"<COLLADA><library_geometries><geometry id="g"><mesh><source id="pos"><float_array id="pa" count="15">0 0 0 1 0 0 0 1 0 5 5 5 0 0 1</float_array>
<technique_common><accessor source="#pa" count="5" stride="3"/></technique_common></source>
<source id="nrm"><float_array id="na" count="3">0 0 1</float_array></source>
<vertices id="v"><input semantic="POSITION" source="#pos"/></vertices>{prims}</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes></COLLADA>"##
            )
        };
        // normals at offset 0, vertices at offset 1: the indices 3 in the normal slots are not points
        let v = parse(
            doc(r##"<triangles count="1"><input semantic="NORMAL" source="#nrm" offset="0"/><input semantic="VERTEX" source="#v" offset="1"/><p>0 0 0 1 0 2</p></triangles>
<polylist count="1"><input semantic="VERTEX" source="#v" offset="0"/><vcount>3</vcount><p>0 1 4</p></polylist>"##)
            .as_bytes(),
            "dae",
        )
        .unwrap();
        assert_eq!(v.len(), 4, "{v:?}");
        assert!(!v.iter().any(|p| near(p, [5.0, 5.0, 5.0])), "{v:?}");
        assert!(v.iter().any(|p| near(p, [0.0, 0.0, 1.0])));
        let e = parse(
            doc(r##"<triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 7</p></triangles>"##)
                .as_bytes(),
            "dae",
        )
        .unwrap_err();
        assert!(e.contains("index 7 is past the 5 points"), "{e}");
    }

    #[test]
    fn collada_nested_units_scale_their_own_subtree() {
        // the geometry in millimetres inside a file in centimetres; the node in metres
        let text = r##"<COLLADA><asset><unit meter="0.01"/></asset>
<library_geometries><geometry id="g"><asset><unit meter="0.001"/></asset><mesh><source id="p"><float_array id="a" count="3">1000 0 0</float_array></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices></mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node><asset><unit meter="1"/></asset><translate>0 2 0</translate><instance_geometry url="#g"/></node>
<node><translate>0 0 300</translate><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes></COLLADA>"##;
        let v = parse(text.as_bytes(), "dae").unwrap();
        assert!(near(&v[0], [1.0, 2.0, 0.0]), "{:?}", v[0]);
        assert!(near(&v[1], [1.0, 0.0, 3.0]), "{:?}", v[1]);
    }

    #[test]
    fn collada_geometry_it_cannot_place_is_an_error_naming_it() {
        let scene = |inner: &str| {
            dae_doc(&format!(
                r##"<library_visual_scenes><visual_scene id="s"><node>{inner}</node></visual_scene></library_visual_scenes>"##
            ))
        };
        for (inner, says) in [
            (
                r##"<instance_node url="#nowhere"/>"##,
                "nothing in the file has id",
            ),
            (r##"<instance_geometry url="other.dae#g"/>"##, "other files"),
            (
                r##"<instance_controller url="#c"/>"##,
                "instance_controller",
            ),
            (
                r##"<lookat>0 0 0 1 0 0 0 0 1</lookat><instance_geometry url="#g"/>"##,
                "lookat",
            ),
            (
                r##"<instance_geometry url="#v"/>"##,
                "does not name a <geometry>",
            ),
        ] {
            let e = parse(scene(inner).as_bytes(), "dae").unwrap_err();
            assert!(e.contains(says), "{inner}: {e}");
        }
        // a node that instances itself
        let e = parse(
            dae_doc(r##"<library_nodes><node id="n"><instance_node url="#n"/></node></library_nodes><library_visual_scenes><visual_scene id="s"><instance_node url="#n"/></visual_scene></library_visual_scenes>"##).as_bytes(),
            "dae",
        )
        .unwrap_err();
        assert!(e.contains("cycle"), "{e}");
        let spline = r##"<COLLADA><library_geometries><geometry id="g"><spline/></geometry></library_geometries><library_visual_scenes><visual_scene id="s"><node><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes></COLLADA>"##;
        assert!(
            parse(spline.as_bytes(), "dae")
                .unwrap_err()
                .contains("<spline>")
        );
        // an accessor that reads past its array
        let long = dae_doc("").replace(r#"count="2" stride="3""#, r#"count="3" stride="3""#);
        assert!(
            parse(long.as_bytes(), "dae")
                .unwrap_err()
                .contains("past the 6 numbers")
        );
        let deep = format!(
            "<COLLADA>{}{}</COLLADA>",
            "<node>".repeat(400),
            "</node>".repeat(400)
        );
        assert!(
            parse(deep.as_bytes(), "dae")
                .unwrap_err()
                .contains("nested more than")
        );
    }

    #[test]
    fn obj_and_stl_vertices_and_refusals() {
        let v = parse(b"o a\nv 0 0 0\nv 1 0 0\nv 0 2 0\nf 1 2 3\n", "obj").unwrap();
        assert_eq!(v.len(), 3);
        assert!(v.iter().any(|p| near(p, [0.0, 2.0, 0.0])));
        assert!(parse(b"v 0 0 0\nf 1 2 9\n", "obj").is_err());
        assert!(parse(b"v 0 0 nan\nf 1 1 1\n", "obj").is_err());
        // a binary STL whose header counts more triangles than the file holds
        let mut stl = vec![0u8; 84];
        stl[80..84].copy_from_slice(&1_000_000u32.to_le_bytes());
        assert!(
            parse(&stl, "stl")
                .unwrap_err()
                .contains("counts 1000000 triangles")
        );
        assert!(
            vertices(Path::new("m.ply"))
                .unwrap_err()
                .contains("give [robot] radius")
        );
    }
}
