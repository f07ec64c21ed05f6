//! Occupancy maps in the ROS `map_server` format: a YAML file (`image`, `resolution`, `origin`,
//! `occupied_thresh`, `free_thresh`, `negate`, `mode`) and its image (PGM, binary or ASCII, or
//! PNG). As `map_server` reads it: a pixel's occupancy is `p = (255 - v) / 255` (`v / 255` with
//! `negate: 1`, `v` the mean of the colour channels); `p > occupied_thresh` is occupied,
//! `p < free_thresh` free, anything between unknown, and **unknown counts as occupied** here.
//! A pixel of a PNG with alpha that is not fully opaque is unknown too, in every mode (stricter
//! than `map_server`, which reads alpha only between the thresholds). `resolution` must be at
//! least [`MIN_RESOLUTION`] and a billionth of the map's reach, so every cell is a cell.
//! Row 0 of the image is the map's top (largest y); `origin` is the pose of the lower-left
//! pixel's corner `(x, y, yaw)`.

use std::path::{Path, PathBuf};
use yaml_rust2::{Yaml, YamlLoader};

/// Most pixels of one map image.
pub const MAX_MAP_PIXELS: usize = 100_000_000;

/// The finest map resolution accepted (m): a micrometre.
pub const MIN_RESOLUTION: f64 = 1e-6;

/// A map read from its YAML.
#[derive(Clone, Debug)]
pub struct OccupancyMap {
    /// Cell side (m).
    pub resolution: f64,
    /// World pose of the lower-left corner of the lower-left cell: x, y, yaw.
    pub origin: [f64; 3],
    /// Width and height in cells.
    pub width: usize,
    /// Height in cells.
    pub height: usize,
    /// Occupied (or unknown) cells as `(column, row from the bottom)`.
    pub occupied: Vec<[u32; 2]>,
}

fn num(y: &Yaml) -> Option<f64> {
    match y {
        Yaml::Real(s) => s.parse().ok(),
        Yaml::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// Reads the map whose YAML is at `path`. Errors name the file and the key.
pub fn read(path: &Path) -> Result<OccupancyMap, String> {
    let at = |e: String| format!("{}: {e}", path.display());
    let text = crate::input::read_text(path, crate::input::Kind::MapYaml).map_err(at)?;
    crate::input::check_yaml_expansion(&text, crate::input::MAX_YAML_NODES).map_err(at)?;
    let docs = YamlLoader::load_from_str(&text).map_err(|e| at(format!("not valid YAML: {e}")))?;
    let doc = docs.first().ok_or_else(|| at("empty YAML".into()))?;
    let key = |k: &str| &doc[k];
    let image = key("image")
        .as_str()
        .ok_or_else(|| at("`image` (the map's image file) is missing".into()))?;
    let resolution = num(key("resolution"))
        .ok_or_else(|| at("`resolution` is missing or not a number".into()))?;
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(at(format!(
            "`resolution` is {resolution}; it must be a positive number of metres"
        )));
    }
    let origin: Vec<f64> = key("origin")
        .as_vec()
        .ok_or_else(|| at("`origin` ([x, y, yaw]) is missing".into()))?
        .iter()
        .map(num)
        .collect::<Option<_>>()
        .ok_or_else(|| at("`origin` must be three numbers".into()))?;
    if origin.len() != 3 || !origin.iter().all(|v| v.is_finite()) {
        return Err(at(
            "`origin` must be three finite numbers [x, y, yaw]".into()
        ));
    }
    let thresh = |k: &str, default: f64| -> Result<f64, String> {
        match key(k) {
            Yaml::BadValue => Ok(default),
            y => num(y)
                .filter(|v| (0.0..=1.0).contains(v))
                .ok_or_else(|| at(format!("`{k}` must be a number in [0, 1]"))),
        }
    };
    let occupied_thresh = thresh("occupied_thresh", 0.65)?;
    let free_thresh = thresh("free_thresh", 0.196)?;
    if free_thresh > occupied_thresh {
        return Err(at("`free_thresh` is above `occupied_thresh`".into()));
    }
    let negate = match key("negate") {
        Yaml::BadValue => false,
        Yaml::Integer(0) | Yaml::Boolean(false) => false,
        Yaml::Integer(1) | Yaml::Boolean(true) => true,
        _ => return Err(at("`negate` must be 0 or 1".into())),
    };
    match key("mode").as_str() {
        None | Some("trinary") | Some("scale") => {}
        Some(m) => {
            return Err(at(format!(
                "`mode: {m}` is not supported (trinary and scale are)"
            )));
        }
    }
    let image_path = {
        let p = PathBuf::from(image);
        if p.is_absolute() {
            p
        } else {
            path.parent().unwrap_or(Path::new(".")).join(p)
        }
    };
    let img =
        read_image(&image_path).map_err(|e| at(format!("image {}: {e}", image_path.display())))?;
    let (width, height) = (img.width, img.height);
    // every cell must be a cell: representable next to the origin and the map's far side
    let extent = (width.max(height) as f64) * resolution;
    let reach = origin[0].abs().max(origin[1].abs()) + extent;
    if resolution < MIN_RESOLUTION || !(resolution > 1e-9 * reach) || !extent.is_finite() {
        return Err(at(format!(
            "`resolution` {resolution} m is too fine: cells must be at least {MIN_RESOLUTION} m and a billionth of the map's reach from the origin ({reach:.3e} m)"
        )));
    }
    let mut occupied = Vec::new();
    for row in 0..height {
        for col in 0..width {
            let k = row * width + col;
            let v = img.grey[k] as f64;
            let p = if negate {
                v / 255.0
            } else {
                (255.0 - v) / 255.0
            };
            // a pixel that is not fully opaque is unknown (stricter than map_server, which
            // looks at alpha only between the thresholds: a wall painted transparent must not
            // become free space), and unknown counts as occupied
            let transparent = img.alpha.as_ref().is_some_and(|a| a[k] < 255);
            if p >= free_thresh || transparent {
                // occupied, or unknown (counted as occupied)
                occupied.push([col as u32, (height - 1 - row) as u32]);
            }
        }
    }
    Ok(OccupancyMap {
        resolution,
        origin: [origin[0], origin[1], origin[2]],
        width,
        height,
        occupied,
    })
}

/// A map image: one grey value 0-255 per pixel, row 0 at the top, and each pixel's alpha when
/// the image has an alpha channel.
#[derive(Clone, Debug, PartialEq)]
pub struct MapImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// The mean of the colour channels of each pixel.
    pub grey: Vec<u8>,
    /// Each pixel's alpha (255 = opaque), if the image has an alpha channel.
    pub alpha: Option<Vec<u8>>,
}

fn read_image(path: &Path) -> Result<MapImage, String> {
    let bytes = crate::input::read_bytes(path, crate::input::Kind::Image)?;
    parse_image(&bytes)
}

/// A map image's contents (PGM P5/P2 or PNG), row 0 at the top.
pub fn parse_image(bytes: &[u8]) -> Result<MapImage, String> {
    if bytes.starts_with(b"\x89PNG") {
        return png_image(bytes);
    }
    if bytes.starts_with(b"P5") || bytes.starts_with(b"P2") {
        return pgm(bytes);
    }
    Err("not a PGM (P5, P2) or PNG image".into())
}

fn pgm(bytes: &[u8]) -> Result<MapImage, String> {
    // header: magic, width, height, maxval, separated by whitespace, `#` comments
    let mut fields = Vec::new();
    let mut i = 2;
    while fields.len() < 3 {
        while i < bytes.len() && (bytes[i].is_ascii_whitespace() || bytes[i] == b'#') {
            if bytes[i] == b'#' {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            } else {
                i += 1;
            }
        }
        let s = i;
        while i < bytes.len() && bytes[i].is_ascii_digit() {
            i += 1;
        }
        if s == i {
            return Err("a truncated or malformed PGM header".into());
        }
        fields.push(
            std::str::from_utf8(&bytes[s..i])
                .unwrap_or("0")
                .parse::<usize>()
                .map_err(|_| "a PGM header number is too large".to_string())?,
        );
    }
    let (w, h, maxval) = (fields[0], fields[1], fields[2]);
    if w == 0 || h == 0 || w.saturating_mul(h) > MAX_MAP_PIXELS {
        return Err(format!("{w} x {h} pixels; between 1 and {MAX_MAP_PIXELS}"));
    }
    if maxval == 0 || maxval > 65535 {
        return Err(format!("maxval {maxval}"));
    }
    let scale = |v: usize| ((v.min(maxval) * 255 + maxval / 2) / maxval) as u8;
    let n = w * h;
    let out = if bytes[1] == b'5' {
        let data = &bytes[(i + 1).min(bytes.len())..];
        let bpp = if maxval > 255 { 2 } else { 1 };
        if data.len() < n * bpp {
            return Err(format!(
                "truncated: {w} x {h} pixels need {} bytes, the file has {}",
                n * bpp,
                data.len()
            ));
        }
        (0..n)
            .map(|k| {
                let v = if bpp == 2 {
                    (data[2 * k] as usize) << 8 | data[2 * k + 1] as usize
                } else {
                    data[k] as usize
                };
                scale(v)
            })
            .collect()
    } else {
        let text = std::str::from_utf8(&bytes[i..])
            .map_err(|_| "the ASCII PGM data is not text".to_string())?;
        let vals: Vec<u8> = text
            .split_ascii_whitespace()
            .take(n)
            .map(|t| {
                t.parse::<usize>()
                    .map(scale)
                    .map_err(|_| format!("{t:?} is not a pixel value"))
            })
            .collect::<Result<_, _>>()?;
        if vals.len() < n {
            return Err(format!(
                "truncated: {n} pixels expected, {} found",
                vals.len()
            ));
        }
        vals
    };
    Ok(MapImage {
        width: w,
        height: h,
        grey: out,
        alpha: None,
    })
}

fn png_image(bytes: &[u8]) -> Result<MapImage, String> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let mut reader = decoder
        .read_info()
        .map_err(|e| format!("not a valid PNG: {e}"))?;
    let (w, h) = {
        let info = reader.info();
        (info.width as usize, info.height as usize)
    };
    if w == 0 || h == 0 || w.saturating_mul(h) > MAX_MAP_PIXELS {
        return Err(format!("{w} x {h} pixels; between 1 and {MAX_MAP_PIXELS}"));
    }
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader
        .next_frame(&mut buf)
        .map_err(|e| format!("not a valid PNG: {e}"))?;
    let ch = info.color_type.samples();
    // grey, grey + alpha, RGB, RGBA: the mean of the colour channels, and the alpha apart
    let colours = if ch >= 3 { 3 } else { 1 };
    let px = &buf[..info.buffer_size()];
    let grey = px
        .chunks(ch)
        .map(|c| (c[..colours].iter().map(|&v| v as u32).sum::<u32>() / colours as u32) as u8)
        .collect();
    // EXPAND turns a tRNS chunk into an alpha channel too
    let alpha = (ch == 2 || ch == 4).then(|| px.chunks(ch).map(|c| c[ch - 1]).collect());
    Ok(MapImage {
        width: w,
        height: h,
        grey,
        alpha,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir() -> PathBuf {
        let d = std::env::temp_dir().join(format!("safe-mra-map-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn pgm_and_png_maps_read_alike() {
        let d = dir();
        // 4 x 3: a wall on the top row, an unknown pixel (205) and free space
        let px: [u8; 12] = [0, 0, 0, 0, 254, 254, 205, 254, 254, 254, 254, 0];
        let mut pgm = b"P5\n# test\n4 3\n255\n".to_vec();
        pgm.extend(px);
        std::fs::write(d.join("m.pgm"), &pgm).unwrap();
        {
            let f = std::fs::File::create(d.join("m.png")).unwrap();
            let mut e = png::Encoder::new(f, 4, 3);
            e.set_color(png::ColorType::Grayscale);
            e.set_depth(png::BitDepth::Eight);
            e.write_header().unwrap().write_image_data(&px).unwrap();
        }
        for img in ["m.pgm", "m.png"] {
            let y = d.join(format!("{img}.yaml"));
            std::fs::write(&y, format!("image: {img}\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")).unwrap();
            let m = read(&y).unwrap();
            assert_eq!((m.width, m.height), (4, 3));
            let mut occ = m.occupied.clone();
            occ.sort();
            // top row (row 2 from the bottom), the unknown pixel, the bottom-right wall
            assert_eq!(
                occ,
                vec![[0, 2], [1, 2], [2, 1], [2, 2], [3, 0], [3, 2]],
                "{img}"
            );
        }
    }

    #[test]
    fn bad_maps_name_the_problem() {
        let d = dir();
        std::fs::write(d.join("ok.pgm"), b"P5 1 1 255\n\x00").unwrap();
        for (yaml, needle) in [
            (
                "image: none.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n",
                "none.pgm",
            ),
            (
                "image: ok.pgm\nresolution: 0\norigin: [0, 0, 0]\n",
                "resolution",
            ),
            ("image: ok.pgm\norigin: [0, 0, 0]\n", "resolution"),
            ("image: ok.pgm\nresolution: 0.1\norigin: [0, 0]\n", "origin"),
            (
                "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nmode: raw\n",
                "raw",
            ),
            (
                "image: ok.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nfree_thresh: 2\n",
                "free_thresh",
            ),
            ("resolution: [1\n", "YAML"),
        ] {
            let y = d.join("bad.yaml");
            std::fs::write(&y, yaml).unwrap();
            let e = read(&y).unwrap_err();
            assert!(e.contains(needle) && e.contains("bad.yaml"), "{yaml}: {e}");
        }
        std::fs::write(d.join("t.pgm"), b"P5 4 4 255\n\x00\x00").unwrap();
        std::fs::write(
            d.join("t.yaml"),
            "image: t.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n",
        )
        .unwrap();
        assert!(read(&d.join("t.yaml")).unwrap_err().contains("truncated"));
    }

    /// PNG alpha was ignored: a wall painted transparent (white, alpha 0) read as free and a
    /// robot drove through it. A pixel that is not fully opaque is unknown, hence occupied.
    #[test]
    fn transparent_pixels_are_unknown_and_so_occupied() {
        let d = dir();
        // 3 x 1 grey + alpha: free opaque, white transparent, white half-transparent
        let px: [u8; 6] = [254, 255, 255, 0, 255, 128];
        {
            let f = std::fs::File::create(d.join("a.png")).unwrap();
            let mut e = png::Encoder::new(f, 3, 1);
            e.set_color(png::ColorType::GrayscaleAlpha);
            e.set_depth(png::BitDepth::Eight);
            e.write_header().unwrap().write_image_data(&px).unwrap();
        }
        let y = d.join("a.yaml");
        std::fs::write(&y, "image: a.png\nresolution: 1.0\norigin: [0, 0, 0]\n").unwrap();
        let mut occ = read(&y).unwrap().occupied;
        occ.sort();
        assert_eq!(occ, vec![[1, 0], [2, 0]]);
    }

    #[test]
    fn resolutions_too_fine_to_make_cells_are_refused() {
        let d = dir();
        let mut pgm = b"P5\n2 1\n255\n".to_vec();
        pgm.extend([0u8, 254]);
        std::fs::write(d.join("r.pgm"), &pgm).unwrap();
        for (res, origin) in [("1e-300", "0"), ("1e-7", "0"), ("1e-5", "1e5")] {
            let y = d.join("r.yaml");
            std::fs::write(
                &y,
                format!("image: r.pgm\nresolution: {res}\norigin: [{origin}, 0, 0]\n"),
            )
            .unwrap();
            let e = read(&y).unwrap_err();
            assert!(e.contains("too fine"), "{res}: {e}");
        }
        let y = d.join("r.yaml");
        std::fs::write(&y, "image: r.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n").unwrap();
        assert_eq!(read(&y).unwrap().occupied, vec![[0, 0]]);
    }
}
