//! SRDF files (MoveIt's semantic robot description): the `<disable_collisions link1 link2>`
//! pairs, the allowed collision matrix that says which link pairs are never checked against
//! each other (adjacent links, links that can never meet, links always in contact).

use crate::input::{self, Kind};
use std::path::Path;

/// The disabled link pairs of the SRDF at `path` (each pair as written; order does not
/// matter).
pub fn disabled_pairs(path: &Path) -> Result<Vec<(String, String)>, String> {
    let text = input::read_text(path, Kind::Robot)?;
    parse(&text)
}

/// The disabled link pairs of SRDF `text`.
pub fn parse(text: &str) -> Result<Vec<(String, String)>, String> {
    input::check_xml_depth(text, input::MAX_XML_DEPTH)?;
    let doc = roxmltree::Document::parse(text).map_err(|e| format!("not a valid SRDF: {e}"))?;
    let root = doc.root_element();
    if !root.has_tag_name("robot") {
        return Err(format!(
            "not an SRDF: the root element is <{}>, not <robot>",
            root.tag_name().name()
        ));
    }
    let mut out = Vec::new();
    for (k, d) in root
        .children()
        .filter(|n| n.has_tag_name("disable_collisions"))
        .enumerate()
    {
        match (d.attribute("link1"), d.attribute("link2")) {
            (Some(a), Some(b)) => out.push((a.to_string(), b.to_string())),
            _ => {
                return Err(format!(
                    "<disable_collisions> {k} needs both link1 and link2"
                ));
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_are_read_and_malformed_files_refused() {
        let p = parse(r#"<robot name="r"><group name="arm"/><disable_collisions link1="a" link2="b" reason="Adjacent"/><disable_collisions link1="c" link2="a" reason="Never"/></robot>"#).unwrap();
        assert_eq!(p, vec![("a".into(), "b".into()), ("c".into(), "a".into())]);
        assert!(
            parse("<robot><disable_collisions link1=\"a\"/></robot>")
                .unwrap_err()
                .contains("link2")
        );
        assert!(parse("<urdf/>").unwrap_err().contains("not an SRDF"));
        assert!(parse("<robot").is_err());
        let fetch =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/mbm/fetch/fetch.srdf");
        if fetch.is_file() {
            assert_eq!(disabled_pairs(&fetch).unwrap().len(), 162);
        }
    }
}
