//! The clearance grids made in this process, for [`Grid::cached`](super::Grid::cached): a
//! scene that gains obstacles (a regrowth, a box seen on the way) takes an earlier grid of
//! its first obstacles and scores its cells against the new ones only.
//!
//! An entry is found by the exact bits of the grid's layout (workspace, cells, driven axes,
//! column spans) and of every obstacle it was scored against, so a hit gives the numbers a
//! fresh grid would. It keeps each cell's column clearance before the sampling's slack is
//! taken off (the slack is the layout's, recomputed), at most [`ENTRIES`] grids of at most
//! [`MAX_CELLS`] cells each (the least recently used dropped first): a few megabytes.

use crate::scene::{Obstacle, Scene};
use std::sync::Mutex;

/// Grids kept (the least recently used is dropped first).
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

/// Kept grids, the most recently used last.
struct Grids(Vec<Entry>);

impl Grids {
    /// The kept grid of the same layout scored against the most of the scene's first
    /// obstacles: how many, and its raw clearances; it becomes the most recently used (a
    /// scene's own grid then stays kept while regrowths keep extending it: first in, first out
    /// dropped it after eight regrowths, each of which keeps its own extended grid).
    fn lookup(&mut self, key: &mut Key) -> (usize, Option<Vec<f64>>) {
        let best = self
            .0
            .iter()
            .enumerate()
            .filter(|(_, e)| {
                e.layout == key.layout
                    && e.count <= key.ends.len()
                    && e.obstacles.as_slice() == key.first(e.count)
            })
            .max_by_key(|(_, e)| e.count)
            .map(|(i, _)| i);
        let Some(i) = best else {
            return (0, None);
        };
        let e = self.0.remove(i);
        key.found_exact = e.count == key.ends.len();
        let found = (e.count, Some(e.raw.clone()));
        self.0.push(e);
        found
    }

    /// Keeps a grid, dropping the least recently used beyond [`ENTRIES`]; one of more than
    /// [`MAX_CELLS`] cells is not kept.
    fn store(&mut self, key: Key, raw: &[f64]) {
        if raw.len() > MAX_CELLS {
            return;
        }
        if self.0.len() >= ENTRIES {
            self.0.remove(0);
        }
        let count = key.ends.len();
        self.0.push(Entry {
            layout: key.layout,
            obstacles: key.obstacles,
            count,
            raw: raw.to_vec(),
        });
    }
}

static GRIDS: Mutex<Grids> = Mutex::new(Grids(Vec::new()));

/// [`Grids::lookup`] in this process's grids; `(0, None)` when none is kept.
pub(super) fn lookup(key: &mut Key) -> (usize, Option<Vec<f64>>) {
    match GRIDS.lock() {
        Ok(mut grids) => grids.lookup(key),
        Err(_) => (0, None),
    }
}

/// [`Grids::store`] in this process's grids.
pub(super) fn store(key: Key, raw: &[f64]) {
    if let Ok(mut grids) = GRIDS.lock() {
        grids.store(key, raw);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Vector;

    /// A scene's grid used as the prefix of twenty regrowths in a row, each keeping its own
    /// extended grid, is still found by the twenty-first (first in, first out lost it at the
    /// ninth), and the extension found is the one scored against the most obstacles.
    #[test]
    fn a_grid_in_use_is_kept_and_the_longest_prefix_found() {
        let mut base = Scene::<2>::new(Vector::<2>::zeros(), Vector::<2>::new(10.0, 10.0)).unwrap();
        base.add_box(Vector::<2>::new(1.0, 1.0), Vector::<2>::new(2.0, 2.0), "a")
            .unwrap();
        let key = |s: &Scene<2>| Key::of(s, 20, &[0, 1], &[(0.0, 10.0), (0.0, 10.0)]);
        let mut grids = Grids(Vec::new());
        grids.store(key(&base), &[1.0]);
        for k in 0..21 {
            let mut s = base.clone();
            let c = Vector::<2>::new(3.0 + 0.2 * k as f64, 5.0);
            s.add_box(c, c.add_scalar(0.1), "box").unwrap();
            let mut kk = key(&s);
            let (known, raw) = grids.lookup(&mut kk);
            assert_eq!(
                (known, raw.as_deref()),
                (1, Some(&[1.0][..])),
                "regrowth {k}"
            );
            assert!(kk.is_new());
            grids.store(kk, &[2.0 + k as f64]);
            // the same scene again: its own grid, exactly
            let mut again = key(&s);
            assert_eq!(grids.lookup(&mut again), (2, Some(vec![2.0 + k as f64])));
            assert!(!again.is_new());
        }
        // a scene that only some kept grid's obstacles begin: none of them is its prefix
        let mut other =
            Scene::<2>::new(Vector::<2>::zeros(), Vector::<2>::new(10.0, 10.0)).unwrap();
        other
            .add_box(Vector::<2>::new(5.0, 5.0), Vector::<2>::new(6.0, 6.0), "b")
            .unwrap();
        assert_eq!(grids.lookup(&mut key(&other)), (0, None));
    }
}
