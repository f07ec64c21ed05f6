//! DAQP (Arnström et al., a dual active-set QP solver in C) for `bench --vs-daqp`: built from its
//! sources only with the bench-only `daqp` feature (see `tools/fetch_daqp.sh`); never part of
//! the library.

use std::ptr::NonNull;

#[repr(C)]
struct MraDaqp {
    _private: [u8; 0],
}

unsafe extern "C" {
    fn mra_daqp_new(
        n: i32,
        m: i32,
        h: *mut f64,
        f: *mut f64,
        a: *mut f64,
        bu: *mut f64,
        bl: *mut f64,
    ) -> *mut MraDaqp;
    fn mra_daqp_solve(
        s: *mut MraDaqp,
        f: *mut f64,
        a: *mut f64,
        bu: *mut f64,
        bl: *mut f64,
        x: *mut f64,
    ) -> i32;
    fn mra_daqp_free(s: *mut MraDaqp);
    fn mra_daqp_quadprog(
        n: i32,
        m: i32,
        h: *mut f64,
        f: *mut f64,
        a: *mut f64,
        bu: *mut f64,
        bl: *mut f64,
        x: *mut f64,
    ) -> i32;
}

/// One QP in DAQP's form: `min 1/2 x'x + f'x` s.t. `bl <= A x <= bu`.
#[derive(Clone, Debug)]
pub struct Qp {
    /// `-K`.
    pub f: Vec<f64>,
    /// Row-major `m x n`.
    pub a: Vec<f64>,
    /// `+inf` rows (DAQP's 1e30).
    pub bu: Vec<f64>,
    /// `b` of `A u >= b`.
    pub bl: Vec<f64>,
}

impl Qp {
    /// `min 1/2 |u - K|^2` s.t. `A u >= b`.
    pub fn from_cbf(target: &[f64], a: &[f64], b: &[f64]) -> Self {
        Qp {
            f: target.iter().map(|v| -v).collect(),
            a: a.to_vec(),
            bu: vec![1e30; b.len()],
            bl: b.to_vec(),
        }
    }
}

/// A DAQP workspace for QPs of one size, re-used for each (update + solve).
pub struct Daqp {
    ptr: NonNull<MraDaqp>,
    n: usize,
    m: usize,
    /// DAQP keeps a pointer to the Hessian: it lives as long as the workspace.
    _h: Box<[f64]>,
}

impl Daqp {
    /// A workspace set up with `first`.
    pub fn new(n: usize, first: &mut Qp) -> Option<Self> {
        let m = first.bl.len();
        let mut h: Box<[f64]> = (0..n * n)
            .map(|k| if k % (n + 1) == 0 { 1.0 } else { 0.0 })
            .collect();
        // SAFETY: every pointer is to a live buffer of the size DAQP reads (n*n, n, m*n, m, m);
        // the Hessian is kept alive in `_h` for the workspace's life.
        let ptr = unsafe {
            mra_daqp_new(
                n as i32,
                m as i32,
                h.as_mut_ptr(),
                first.f.as_mut_ptr(),
                first.a.as_mut_ptr(),
                first.bu.as_mut_ptr(),
                first.bl.as_mut_ptr(),
            )
        };
        NonNull::new(ptr).map(|ptr| Daqp { ptr, n, m, _h: h })
    }

    /// Solves `qp` (same size) into `x`; DAQP's exit flag (1 = optimal).
    pub fn solve(&mut self, qp: &mut Qp, x: &mut [f64]) -> i32 {
        assert!(qp.f.len() == self.n && qp.bl.len() == self.m && x.len() == self.n);
        // SAFETY: sizes checked above; DAQP reads the data during the call only (the workspace
        // keeps the pointers, but every call passes fresh ones before solving).
        unsafe {
            mra_daqp_solve(
                self.ptr.as_ptr(),
                qp.f.as_mut_ptr(),
                qp.a.as_mut_ptr(),
                qp.bu.as_mut_ptr(),
                qp.bl.as_mut_ptr(),
                x.as_mut_ptr(),
            )
        }
    }
}

impl Drop for Daqp {
    fn drop(&mut self) {
        // SAFETY: the pointer came from mra_daqp_new and is freed once.
        unsafe { mra_daqp_free(self.ptr.as_ptr()) }
    }
}

/// The one-shot solve (setup, solve, free), as `daqp.solve` in Python does.
pub fn quadprog(qp: &mut Qp, x: &mut [f64]) -> i32 {
    let n = qp.f.len();
    let m = qp.bl.len();
    let mut h: Vec<f64> = (0..n * n)
        .map(|k| if k % (n + 1) == 0 { 1.0 } else { 0.0 })
        .collect();
    assert!(x.len() == n && qp.a.len() == n * m);
    // SAFETY: every buffer has the size DAQP reads, and lives through the call.
    unsafe {
        mra_daqp_quadprog(
            n as i32,
            m as i32,
            h.as_mut_ptr(),
            qp.f.as_mut_ptr(),
            qp.a.as_mut_ptr(),
            qp.bu.as_mut_ptr(),
            qp.bl.as_mut_ptr(),
            x.as_mut_ptr(),
        )
    }
}
