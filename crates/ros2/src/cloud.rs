//! `/points`: a sensor_msgs/PointCloud2's x, y, z (FLOAT32 or FLOAT64 fields, either byte
//! order), every layout field checked against the data before a byte is read. Points that are
//! not finite (a non-dense cloud's gaps) are skipped.

use crate::msg::PointCloud2;

/// Most points taken from one cloud (a 2048 x 2048 depth image).
pub const MAX_POINTS: usize = 1 << 22;

const FLOAT32: u8 = 7;
const FLOAT64: u8 = 8;

/// The cloud's points, or what is wrong with its layout.
pub fn points(msg: &PointCloud2) -> Result<Vec<[f64; 3]>, String> {
    let n = msg.width as usize * msg.height as usize;
    if n > MAX_POINTS {
        return Err(format!("{n} points; at most {MAX_POINTS}"));
    }
    let step = msg.point_step as usize;
    let row = msg.row_step as usize;
    if msg.width as usize * step > row && msg.height > 0 {
        return Err(format!(
            "row_step {row} is less than width {} x point_step {step}",
            msg.width
        ));
    }
    if msg.data.len() < row * msg.height as usize {
        return Err(format!(
            "{} bytes of data for {} rows of {row}",
            msg.data.len(),
            msg.height
        ));
    }
    let field = |name: &str| -> Result<(usize, u8), String> {
        let f = msg
            .fields
            .iter()
            .find(|f| f.name == name)
            .ok_or_else(|| format!("no field {name:?}"))?;
        let size = match f.datatype {
            FLOAT32 => 4,
            FLOAT64 => 8,
            t => {
                return Err(format!(
                    "field {name:?} has type {t}; FLOAT32 (7) or FLOAT64 (8) needed"
                ));
            }
        };
        if f.offset as usize + size > step {
            return Err(format!(
                "field {name:?} at offset {} does not fit a point of {step} bytes",
                f.offset
            ));
        }
        Ok((f.offset as usize, f.datatype))
    };
    let xyz = [field("x")?, field("y")?, field("z")?];
    let big = msg.is_bigendian;
    let read = |at: usize, ty: u8| -> f64 {
        if ty == FLOAT32 {
            let b: [u8; 4] = msg.data[at..at + 4].try_into().expect("4 bytes");
            f64::from(if big {
                f32::from_be_bytes(b)
            } else {
                f32::from_le_bytes(b)
            })
        } else {
            let b: [u8; 8] = msg.data[at..at + 8].try_into().expect("8 bytes");
            if big {
                f64::from_be_bytes(b)
            } else {
                f64::from_le_bytes(b)
            }
        }
    };
    let mut out = Vec::with_capacity(n);
    for r in 0..msg.height as usize {
        for c in 0..msg.width as usize {
            let base = r * row + c * step;
            let p = xyz.map(|(off, ty)| read(base + off, ty));
            if p.iter().all(|v| v.is_finite()) {
                out.push(p);
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::msg::PointField;

    fn cloud(pts: &[[f32; 3]], big: bool) -> PointCloud2 {
        let fields = ["x", "y", "z"]
            .iter()
            .enumerate()
            .map(|(k, n)| PointField {
                name: n.to_string(),
                offset: 4 * k as u32,
                datatype: FLOAT32,
                count: 1,
            })
            .collect();
        let mut data = Vec::new();
        for p in pts {
            for v in p {
                data.extend(if big {
                    v.to_be_bytes()
                } else {
                    v.to_le_bytes()
                });
            }
            data.extend([0u8; 4]); // padding: a 16-byte point, as PCL writes them
        }
        PointCloud2 {
            height: 1,
            width: pts.len() as u32,
            fields,
            is_bigendian: big,
            point_step: 16,
            row_step: 16 * pts.len() as u32,
            data,
            ..Default::default()
        }
    }

    #[test]
    fn points_are_read_in_either_byte_order_and_gaps_skipped() {
        let pts = [[1.0, 2.0, 3.0], [f32::NAN, 0.0, 0.0], [-0.5, 0.25, 8.0]];
        for big in [false, true] {
            let got = points(&cloud(&pts, big)).unwrap();
            assert_eq!(got, vec![[1.0, 2.0, 3.0], [-0.5, 0.25, 8.0]]);
        }
    }

    #[test]
    fn a_layout_that_does_not_fit_its_data_is_refused() {
        let good = cloud(&[[1.0, 2.0, 3.0]; 4], false);
        let mut short = good.clone();
        short.data.truncate(40);
        assert!(points(&short).unwrap_err().contains("bytes of data"));
        let mut wide = good.clone();
        wide.fields[2].offset = 14;
        assert!(points(&wide).unwrap_err().contains("does not fit"));
        let mut ints = good.clone();
        ints.fields[0].datatype = 5;
        assert!(points(&ints).unwrap_err().contains("FLOAT32"));
        let mut no_z = good.clone();
        no_z.fields.pop();
        assert!(points(&no_z).unwrap_err().contains("\"z\""));
        let mut rows = good;
        rows.row_step = 8;
        assert!(points(&rows).unwrap_err().contains("row_step"));
    }
}
