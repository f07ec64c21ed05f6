//! The control core does not allocate per step: after the first call, forward kinematics,
//! constraint assembly, the QP and the step guard run with zero heap allocations (counted by a
//! wrapping global allocator).

use safe_mra::control::{FilterParams, SafetyFilter, StepGuard};
use safe_mra::testing::{SplitMix, mra_instance, random_mra};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts allocations made by this thread while counting is on (the test harness's own threads
/// allocate concurrently and must not count).
struct Counting;

thread_local! {
    static ON: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}

fn note() {
    let _ = ON.try_with(|on| {
        if on.get() {
            let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        }
    });
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn a_control_step_does_not_allocate() {
    let mut rng = SplitMix::new(3);
    for n_ep in [2usize, 5, 20] {
        let robot = random_mra(&mut rng, n_ep);
        let inst: Vec<_> = (0..32).map(|_| mra_instance(&mut rng, &robot)).collect();
        let mut filter = SafetyFilter::new(&robot);
        let mut guard = StepGuard::new(&robot);
        let params = FilterParams::default();
        let mut u = vec![0.0; inst[0].nominal.len()];
        // one full control step (filter + guard) per instance
        let mut steps = |u: &mut Vec<f64>| {
            for i in &inst {
                let out = filter
                    .filter(&robot, &i.config, &i.ellipsoid, &i.nominal, &params)
                    .unwrap();
                u.copy_from_slice(out.u);
                guard.certify(
                    &robot,
                    &i.config,
                    &filter.kinematics().points,
                    u,
                    &i.ellipsoid,
                    0.01,
                );
            }
        };
        // warm-up: the first calls may size buffers
        steps(&mut u);
        COUNT.with(|c| c.set(0));
        ON.with(|on| on.set(true));
        for _ in 0..10 {
            steps(&mut u);
        }
        ON.with(|on| on.set(false));
        let count = COUNT.with(|c| c.get());
        assert_eq!(count, 0, "N_ep = {n_ep}: {count} allocations in 320 steps");
    }
}

/// Counts the allocations of `steps` run ten times after one warm-up call.
fn allocations(mut steps: impl FnMut()) -> usize {
    steps();
    COUNT.with(|c| c.set(0));
    ON.with(|on| on.set(true));
    for _ in 0..10 {
        steps();
    }
    ON.with(|on| on.set(false));
    COUNT.with(|c| c.get())
}

/// A polytope safe set (one row per face and edge point) and a URDF robot (the built-in
/// `mobile_arm`: joint-limit rows, rate-limit box, fitted bodies) also step without allocating.
#[test]
fn polytope_steps_and_urdf_robot_steps_do_not_allocate() {
    use safe_mra::geometry::Polytope;
    use safe_mra::kinematics::Kinematics;
    use safe_mra::scenario::{Scenario, builtin};
    let mut rng = SplitMix::new(5);
    let robot = random_mra(&mut rng, 6);
    let inst: Vec<_> = (0..32).map(|_| mra_instance(&mut rng, &robot)).collect();
    // the bounding box of each instance's ellipsoid, a 6-face polytope around the arm
    let boxes: Vec<Polytope<3>> = inst
        .iter()
        .map(|i| {
            let c = i.ellipsoid.center();
            let m = i.ellipsoid.matrix();
            let half = nalgebra::Vector3::from_fn(|k, _| 1.0 / m[(k, k)].sqrt() * 1.5);
            Polytope::from_box(&(c - half), &(c + half))
        })
        .collect();
    let mut filter = SafetyFilter::new(&robot);
    let mut guard = StepGuard::new(&robot);
    let params = FilterParams::default();
    let mut u = vec![0.0; robot.inputs()];
    let n = allocations(|| {
        for (i, p) in inst.iter().zip(&boxes) {
            let out = filter
                .filter(&robot, &i.config, p, &i.nominal, &params)
                .unwrap();
            u.copy_from_slice(out.u);
            guard.certify(
                &robot,
                &i.config,
                &filter.kinematics().points,
                &mut u,
                p,
                0.01,
            );
        }
    });
    assert_eq!(n, 0, "polytope safe set: {n} allocations");

    let Some(Ok(Scenario::D3(p))) = builtin("mobile_arm") else {
        panic!("mobile_arm is a 3D built-in");
    };
    let robot = &p.robot;
    let set = p.scene.workspace_polytope();
    let mut filter = SafetyFilter::new(robot);
    let mut guard = StepGuard::new(robot);
    let hi: Vec<f64> = (0..robot.inputs()).map(|_| 1.0).collect();
    let lo: Vec<f64> = hi.iter().map(|v| -v).collect();
    let params = FilterParams {
        lower: Some(&lo),
        upper: Some(&hi),
        ..FilterParams::default()
    };
    let nominal: Vec<Vec<f64>> = (0..16)
        .map(|_| (0..robot.inputs()).map(|_| rng.range(-2.0, 2.0)).collect())
        .collect();
    let q = p.start.clone();
    let mut u = vec![0.0; robot.inputs()];
    let n = allocations(|| {
        for k in &nominal {
            let out = filter.filter(robot, &q, &set, k, &params).unwrap();
            u.copy_from_slice(out.u);
            guard.certify(robot, &q, &filter.kinematics().points, &mut u, &set, 0.01);
        }
    });
    assert_eq!(n, 0, "URDF robot: {n} allocations");
}
