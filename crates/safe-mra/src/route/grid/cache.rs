//! The clearance grids made in this process, for [`Grid::cached`](super::Grid::cached): a
//! scene that gains obstacles (a regrowth, a box seen on the way) takes an earlier grid of
//! its first obstacles and scores its cells against the new ones only.
//!
//! An entry is found by the exact bits of the grid's layout (workspace, cells, driven axes,
//! column spans) and of every obstacle it was scored against, so a hit gives the numbers a
//! fresh grid would. It keeps each cell's column clearance before the sampling's slack is
//! taken off (the slack is the layout's, recomputed), at most [`ENTRIES`] grids of at most
//! [`MAX_CELLS`] cells each: a few megabytes.

use crate::scene::{Obstacle, Scene};
use std::sync::Mutex;

/// Grids kept (the oldest is dropped first).
const ENTRIES: usize = 8;
/// A grid with more cells is not kept (8 MB of clearances).
const MAX_CELLS: usize = 1 << 20;

/// A grid's layout and obstacles, as bits.
pub(super) struct Key {
    layout: Vec<u64>,
    /// Every obstacle's bits, one after another; `ends[i]`: where obstacle `i`'s end.
    obstacles: Vec<u64>,
    ends: Vec<usize>,
    /// Whether the scene's grid itself was found (set by [`lookup`]).
    found_exact: bool,
}

impl Key {
    pub(super) fn of<const D: usize>(
        scene: &Scene<D>,
        cells: usize,
        free: &[usize],
        fixed: &[(f64, f64)],
    ) -> Self {
        let mut layout = vec![D as u64, cells as u64, free.len() as u64];
        layout.extend(free.iter().map(|&k| k as u64));
        layout.extend(
            scene
                .lower
                .iter()
                .chain(scene.upper.iter())
                .map(|v| v.to_bits()),
        );
        layout.extend(fixed.iter().flat_map(|(a, b)| [a.to_bits(), b.to_bits()]));
        let mut obstacles = Vec::new();
        let mut ends = Vec::with_capacity(scene.obstacles.len());
        for ob in &scene.obstacles {
            push_bits(ob, &mut obstacles);
            ends.push(obstacles.len());
        }
        Key {
            layout,
            obstacles,
            ends,
            found_exact: false,
        }
    }

    /// Whether no kept grid is this scene's own (it is then worth keeping).
    pub(super) fn is_new(&self) -> bool {
        !self.found_exact
    }

    /// The bits of the scene's first `n` obstacles.
    fn first(&self, n: usize) -> &[u64] {
        let end = if n == 0 { 0 } else { self.ends[n - 1] };
        &self.obstacles[..end]
    }
}

/// An obstacle's bits: what its clearance bound reads (bounding box and facets), with the
/// facet count, so that two lists of obstacles agree bit for bit only obstacle by obstacle.
fn push_bits<const D: usize>(ob: &Obstacle<D>, out: &mut Vec<u64>) {
    out.push(ob.polytope.offsets.len() as u64);
    out.extend(ob.lower.iter().chain(ob.upper.iter()).map(|v| v.to_bits()));
    for (a, b) in ob.polytope.normals.iter().zip(&ob.polytope.offsets) {
        out.extend(a.iter().map(|v| v.to_bits()));
        out.push(b.to_bits());
    }
}

/// A kept grid: its key's layout, how many obstacles it was scored against and their bits,
/// and each cell's clearance before the slack.
struct Entry {
    layout: Vec<u64>,
    obstacles: Vec<u64>,
    count: usize,
    raw: Vec<f64>,
}

static GRIDS: Mutex<Vec<Entry>> = Mutex::new(Vec::new());

/// The kept grid of the same layout scored against the most of the scene's first obstacles:
/// how many, and its raw clearances. `(0, None)` when none is kept.
pub(super) fn lookup(key: &mut Key) -> (usize, Option<Vec<f64>>) {
    let Ok(grids) = GRIDS.lock() else {
        return (0, None);
    };
    let best = grids
        .iter()
        .filter(|e| {
            e.layout == key.layout
                && e.count <= key.ends.len()
                && e.obstacles.as_slice() == key.first(e.count)
        })
        .max_by_key(|e| e.count);
    match best {
        Some(e) => {
            key.found_exact = e.count == key.ends.len();
            (e.count, Some(e.raw.clone()))
        }
        None => (0, None),
    }
}

/// Keeps the scene's grid (its raw clearances), dropping the oldest beyond [`ENTRIES`].
pub(super) fn store(key: Key, raw: &[f64]) {
    if raw.len() > MAX_CELLS {
        return;
    }
    let Ok(mut grids) = GRIDS.lock() else {
        return;
    };
    if grids.len() >= ENTRIES {
        grids.remove(0);
    }
    let count = key.ends.len();
    grids.push(Entry {
        layout: key.layout,
        obstacles: key.obstacles,
        count,
        raw: raw.to_vec(),
    });
}
