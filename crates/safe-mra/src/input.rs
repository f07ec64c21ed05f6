//! Bounded reading of input files: every file a user names (scenario, URDF, SRDF, mesh, cloud,
//! map, image, saved regions) goes through here, so nothing a file says can make the process
//! read without bound, recurse without bound or expand without bound.
//!
//! - [`read_bytes`] / [`read_text`]: the path must be a regular file (not `/dev/zero`, a FIFO or
//!   a folder) no larger than the cap of its [`Kind`], checked from its metadata before reading
//!   and again while reading (a file that grows underneath is cut off at the cap and refused);
//! - [`check_xml_depth`]: XML nested deeper than [`MAX_XML_DEPTH`] is refused before any
//!   recursive parser sees it (a 120 KB URDF of nested elements overflows a serde stack);
//! - [`check_yaml_expansion`]: YAML whose aliases would expand to more than
//!   [`MAX_YAML_NODES`] nodes is refused before it is loaded (a 1 KB "billion laughs" file).

use std::io::Read;
use std::path::Path;

/// What kind of file is read: each has its own size cap.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A scenario or scene TOML file.
    Scenario,
    /// A URDF or SRDF file.
    Robot,
    /// A collision mesh (STL, COLLADA, OBJ).
    Mesh,
    /// A point cloud (PLY, PCD, xyz/csv/txt).
    Cloud,
    /// A map's YAML file.
    MapYaml,
    /// A map's image (PGM, PNG).
    Image,
    /// A saved-regions JSON file.
    Regions,
    /// A seeds file or any other small text input.
    Text,
    /// A table of poses (CSV, as `trajectory.csv`).
    Table,
}

impl Kind {
    /// The largest file of this kind that is read (bytes).
    pub const fn cap(self) -> u64 {
        const MIB: u64 = 1 << 20;
        match self {
            Kind::Scenario | Kind::MapYaml | Kind::Text => 16 * MIB,
            Kind::Robot => 32 * MIB,
            Kind::Mesh => 256 * MIB,
            Kind::Cloud => 1024 * MIB,
            Kind::Image => 256 * MIB,
            Kind::Regions | Kind::Table => 256 * MIB,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Kind::Scenario => "scenario",
            Kind::Robot => "robot description",
            Kind::Mesh => "mesh",
            Kind::Cloud => "point cloud",
            Kind::MapYaml => "map YAML",
            Kind::Image => "image",
            Kind::Regions => "regions",
            Kind::Text => "text",
            Kind::Table => "table",
        }
    }
}

/// XML elements (and YAML collections) nested deeper than this are refused (real URDFs nest 4
/// deep, COLLADA scenes a few dozen).
pub const MAX_XML_DEPTH: usize = 256;

/// YAML whose aliases would expand to more nodes than this is refused.
pub const MAX_YAML_NODES: usize = 100_000;

/// Reads the file at `path` whole, if it is a regular file of at most `kind.cap()` bytes. The
/// error says why not (without the path: callers name the file).
pub fn read_bytes(path: &Path, kind: Kind) -> Result<Vec<u8>, String> {
    let cap = kind.cap();
    let meta = std::fs::metadata(path).map_err(|e| format!("cannot read: {e}"))?;
    if !meta.is_file() {
        return Err(format!(
            "is not a regular file (a device, pipe or folder); a {} must be a file",
            kind.name()
        ));
    }
    if meta.len() > cap {
        return Err(too_big(meta.len(), kind));
    }
    let f = std::fs::File::open(path).map_err(|e| format!("cannot read: {e}"))?;
    let mut out = Vec::with_capacity(meta.len() as usize);
    f.take(cap + 1)
        .read_to_end(&mut out)
        .map_err(|e| format!("cannot read: {e}"))?;
    if out.len() as u64 > cap {
        return Err(too_big(out.len() as u64, kind));
    }
    Ok(out)
}

fn too_big(len: u64, kind: Kind) -> String {
    format!(
        "is {len} bytes, more than the {} MiB a {} file may have",
        kind.cap() >> 20,
        kind.name()
    )
}

/// [`read_bytes`] as UTF-8 text.
pub fn read_text(path: &Path, kind: Kind) -> Result<String, String> {
    String::from_utf8(read_bytes(path, kind)?).map_err(|e| {
        format!(
            "is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        )
    })
}

/// Refuses XML whose elements nest deeper than `max`. A scan of the tags alone (comments,
/// CDATA, processing instructions and declarations skipped; quoted attribute values may hold
/// `>`), so it runs before, and protects, any recursive parser.
pub fn check_xml_depth(text: &str, max: usize) -> Result<(), String> {
    let b = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    let skip_to = |from: usize, end: &[u8]| -> usize {
        b[from..]
            .windows(end.len())
            .position(|w| w == end)
            .map_or(b.len(), |p| from + p + end.len())
    };
    while let Some(p) = b[i..].iter().position(|&c| c == b'<') {
        let at = i + p;
        let rest = &b[at..];
        if rest.starts_with(b"<!--") {
            i = skip_to(at + 4, b"-->");
        } else if rest.starts_with(b"<![CDATA[") {
            i = skip_to(at + 9, b"]]>");
        } else if rest.starts_with(b"<?") {
            i = skip_to(at + 2, b"?>");
        } else if rest.starts_with(b"<!") {
            i = skip_to(at + 2, b">");
        } else if rest.starts_with(b"</") {
            depth = depth.saturating_sub(1);
            i = skip_to(at + 2, b">");
        } else {
            // an opening tag: find its end outside quotes
            let mut j = at + 1;
            let mut quote = 0u8;
            while j < b.len() {
                let c = b[j];
                if quote != 0 {
                    if c == quote {
                        quote = 0;
                    }
                } else if c == b'"' || c == b'\'' {
                    quote = c;
                } else if c == b'>' {
                    break;
                }
                j += 1;
            }
            let self_closing = j > at + 1 && j < b.len() && b[j - 1] == b'/';
            if !self_closing {
                depth += 1;
                if depth > max {
                    return Err(format!(
                        "XML elements are nested more than {max} deep (at byte {at}); refused"
                    ));
                }
            }
            i = (j + 1).min(b.len());
        }
    }
    Ok(())
}

/// Refuses YAML whose alias expansion would make more than `max` nodes: the events are
/// counted with every alias weighing what its anchored node weighs (and nested aliases what
/// theirs do), so a file of nested aliases is refused before a loader clones anything.
pub fn check_yaml_expansion(text: &str, max: usize) -> Result<(), String> {
    use yaml_rust2::parser::{Event, MarkedEventReceiver, Parser};
    use yaml_rust2::scanner::Marker;
    struct Count {
        /// nodes so far (aliases expanded), saturating
        total: usize,
        /// per anchor id: its node count
        anchors: std::collections::HashMap<usize, usize>,
        /// open collections: (anchor id, total when opened)
        open: Vec<(usize, usize)>,
        deepest: usize,
    }
    impl MarkedEventReceiver for Count {
        fn on_event(&mut self, ev: Event, _: Marker) {
            match ev {
                Event::Scalar(_, _, aid, _) => {
                    self.total = self.total.saturating_add(1);
                    if aid > 0 {
                        self.anchors.insert(aid, 1);
                    }
                }
                Event::SequenceStart(aid, _) | Event::MappingStart(aid, _) => {
                    self.total = self.total.saturating_add(1);
                    self.open.push((aid, self.total));
                    self.deepest = self.deepest.max(self.open.len());
                }
                Event::SequenceEnd | Event::MappingEnd => {
                    if let Some((aid, start)) = self.open.pop()
                        && aid > 0
                    {
                        self.anchors.insert(aid, self.total - start + 1);
                    }
                }
                Event::Alias(aid) => {
                    let n = self.anchors.get(&aid).copied().unwrap_or(1);
                    self.total = self.total.saturating_add(n);
                }
                _ => {}
            }
        }
    }
    let mut count = Count {
        total: 0,
        anchors: Default::default(),
        open: Vec::new(),
        deepest: 0,
    };
    let mut parser = Parser::new_from_str(text);
    parser
        .load(&mut count, true)
        .map_err(|e| format!("not valid YAML: {e}"))?;
    if count.deepest > MAX_XML_DEPTH {
        return Err(format!(
            "YAML collections are nested more than {MAX_XML_DEPTH} deep; refused"
        ));
    }
    if count.total > max {
        return Err(format!(
            "its aliases expand to more than {max} YAML nodes; refused"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_folders_and_oversized_files_are_refused_before_reading() {
        let e = read_bytes(Path::new("/dev/zero"), Kind::Cloud).unwrap_err();
        assert!(e.contains("not a regular file"), "{e}");
        let e = read_bytes(&std::env::temp_dir(), Kind::Mesh).unwrap_err();
        assert!(e.contains("not a regular file"), "{e}");
        // a sparse file one byte over the cap: refused from its size, never read
        let p = std::env::temp_dir().join(format!("safe-mra-big-{}", std::process::id()));
        let f = std::fs::File::create(&p).unwrap();
        f.set_len(Kind::Scenario.cap() + 1).unwrap();
        let e = read_text(&p, Kind::Scenario).unwrap_err();
        assert!(e.contains("more than the 16 MiB"), "{e}");
        f.set_len(5).unwrap();
        assert_eq!(read_bytes(&p, Kind::Scenario).unwrap(), vec![0; 5]);
        std::fs::write(&p, [0xff, 0xfe]).unwrap();
        assert!(read_text(&p, Kind::Text).unwrap_err().contains("UTF-8"));
        std::fs::remove_file(&p).ok();
    }

    #[test]
    fn xml_depth_counts_elements_not_comments_or_quoted_brackets() {
        let deep = "<a>".repeat(300) + &"</a>".repeat(300);
        assert!(check_xml_depth(&deep, MAX_XML_DEPTH).is_err());
        let ok = "<a>".repeat(200) + &"</a>".repeat(200);
        assert!(check_xml_depth(&ok, MAX_XML_DEPTH).is_ok());
        // self-closing siblings, comments, CDATA and `>` inside quotes do not nest
        let flat = format!(
            "<?xml version=\"1.0\"?><!DOCTYPE x><r>{}<!-- <a><a><a> --><![CDATA[<a><a>]]></r>",
            "<b x=\"1 > 0\"/>".repeat(1000)
        );
        assert!(check_xml_depth(&flat, 2).is_ok());
        assert!(check_xml_depth("<r><a><b/></a></r>", 1).is_err());
    }

    #[test]
    fn yaml_alias_bombs_are_refused_and_ordinary_yaml_passes() {
        let mut bomb = String::from("a: &a [x, x, x, x, x, x, x, x, x, x]\n");
        for k in 1..9 {
            let prev = (b'a' + k - 1) as char;
            let this = (b'a' + k) as char;
            bomb += &format!(
                "{this}: &{this} [*{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}, *{prev}]\n"
            );
        }
        assert!(bomb.len() < 1024);
        let e = check_yaml_expansion(&bomb, MAX_YAML_NODES).unwrap_err();
        assert!(e.contains("aliases expand"), "{e}");
        let map = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nbase: &o [1, 2]\nsame: *o\n";
        assert!(check_yaml_expansion(map, MAX_YAML_NODES).is_ok());
        assert!(check_yaml_expansion("a: [", MAX_YAML_NODES).is_err());
        let nested = "[".repeat(300) + &"]".repeat(300);
        let e = check_yaml_expansion(&nested, MAX_YAML_NODES).unwrap_err();
        assert!(e.contains("nested") || e.contains("recursion"), "{e}");
    }
}
