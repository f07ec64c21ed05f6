//! A simulated range sensor: rays from a pose against the scene's obstacles (exact ray-polytope
//! intersection, the slab method over the facets), like a spinning lidar (3D: a grid of azimuth
//! and elevation; 2D: a ring in the plane). What it returns is what `cloud` obstacles read, so
//! examples need no external data.

use super::Scene;
use crate::geometry::Vector;
use crate::rng::SplitMix;

/// How the sensor samples.
#[derive(Clone, Copy, Debug)]
pub struct ScanSettings {
    /// Angle between neighbouring rays in azimuth (degrees).
    pub h_res_deg: f64,
    /// Angle between neighbouring rays in elevation (degrees; 3D only).
    pub v_res_deg: f64,
    /// Elevations from `-v_fov_deg / 2` to `+v_fov_deg / 2` (degrees; 3D only).
    pub v_fov_deg: f64,
    /// Standard deviation of the range noise (m), Gaussian along each ray.
    pub noise: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl Default for ScanSettings {
    fn default() -> Self {
        ScanSettings {
            h_res_deg: 1.0,
            v_res_deg: 2.0,
            v_fov_deg: 120.0,
            noise: 0.0,
            seed: 1,
        }
    }
}

/// Most rays of one scan.
pub const MAX_RAYS: usize = 20_000_000;

/// The distance along the ray `p + t d` (t >= 0, `d` unit) to the first obstacle, if any.
pub fn cast<const D: usize>(scene: &Scene<D>, p: &Vector<D>, d: &Vector<D>) -> Option<f64> {
    let mut best = f64::INFINITY;
    'obstacles: for ob in &scene.obstacles {
        let (mut t0, mut t1) = (0.0f64, best);
        for (a, b) in ob.polytope.normals.iter().zip(&ob.polytope.offsets) {
            let ad = a.dot(d);
            let slack = b - a.dot(p);
            if ad.abs() < 1e-15 {
                if slack < 0.0 {
                    continue 'obstacles;
                }
                continue;
            }
            let t = slack / ad;
            if ad < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                continue 'obstacles;
            }
        }
        best = best.min(t0);
    }
    best.is_finite().then_some(best)
}

/// The hits of a scan from each pose `(position, yaw)`; rays that hit nothing return nothing.
pub fn scan<const D: usize>(
    scene: &Scene<D>,
    poses: &[(Vector<D>, f64)],
    s: &ScanSettings,
) -> Result<Vec<[f64; 3]>, String> {
    if !(s.h_res_deg > 0.0 && s.h_res_deg.is_finite()) {
        return Err("--h-res must be a positive angle".into());
    }
    if D == 3
        && !(s.v_res_deg > 0.0
            && s.v_res_deg.is_finite()
            && s.v_fov_deg >= 0.0
            && s.v_fov_deg <= 180.0)
    {
        return Err("--v-res must be a positive angle and --v-fov in [0, 180]".into());
    }
    if !(s.noise >= 0.0 && s.noise.is_finite()) {
        return Err("--noise must be >= 0".into());
    }
    let na = (360.0 / s.h_res_deg).round().max(1.0) as usize;
    let ne = if D == 3 {
        (s.v_fov_deg / s.v_res_deg).floor() as usize + 1
    } else {
        1
    };
    if na.saturating_mul(ne).saturating_mul(poses.len()) > MAX_RAYS {
        return Err(format!("more than {MAX_RAYS} rays; use coarser angles"));
    }
    let mut rng = SplitMix::new(s.seed);
    let mut out = Vec::new();
    for (p, yaw) in poses {
        if let Some(i) = scene
            .obstacles
            .iter()
            .position(|o| o.polytope.contains(p, 0.0))
        {
            return Err(format!(
                "the pose {:?} is inside obstacle {i}",
                p.as_slice()
            ));
        }
        for e in 0..ne {
            let el = if D == 3 && ne > 1 {
                (-s.v_fov_deg / 2.0 + e as f64 * s.v_res_deg).to_radians()
            } else {
                0.0
            };
            for a in 0..na {
                let az = yaw + (a as f64 * 360.0 / na as f64).to_radians();
                let dir3 = [el.cos() * az.cos(), el.cos() * az.sin(), el.sin()];
                let d = Vector::<D>::from_fn(|k, _| dir3[k]);
                if let Some(t) = cast(scene, p, &d) {
                    let t = (t + s.noise * rng.normal()).max(0.0);
                    let mut h = [0.0; 3];
                    for k in 0..D {
                        h[k] = p[k] + t * d[k];
                    }
                    out.push(h);
                }
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rays_hit_the_nearest_face() {
        let mut s = Scene::<3>::new(Vector::<3>::zeros(), Vector::<3>::repeat(10.0)).unwrap();
        s.add_box(
            Vector::<3>::new(4.0, 4.0, 0.0),
            Vector::<3>::new(5.0, 6.0, 10.0),
            "a",
        )
        .unwrap();
        s.add_box(
            Vector::<3>::new(7.0, 4.0, 0.0),
            Vector::<3>::new(8.0, 6.0, 10.0),
            "b",
        )
        .unwrap();
        let p = Vector::<3>::new(1.0, 5.0, 5.0);
        assert!((cast(&s, &p, &Vector::<3>::x()).unwrap() - 3.0).abs() < 1e-12);
        assert!(cast(&s, &p, &(-Vector::<3>::x())).is_none());
        let pts = scan(&s, &[(p, 0.0)], &ScanSettings::default()).unwrap();
        assert!(!pts.is_empty());
        // every hit is on the surface of an obstacle
        for h in &pts {
            let x = Vector::<3>::from_column_slice(h);
            let d = s
                .obstacles
                .iter()
                .map(|o| o.polytope.max_violation(&x))
                .fold(f64::INFINITY, f64::min);
            assert!(d.abs() < 1e-9, "{h:?} {d}");
        }
        assert!(
            scan(
                &s,
                &[(Vector::<3>::new(4.5, 5.0, 1.0), 0.0)],
                &ScanSettings::default()
            )
            .unwrap_err()
            .contains("inside")
        );
    }
}
