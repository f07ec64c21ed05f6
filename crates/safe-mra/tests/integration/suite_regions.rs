//! Every region the generated scene suite builds is exact: the 50-scene suite (`safe-mra
//! suite`, seed 0: mazes `100 + i` for even `i`, box fields `200 + i` with `2 + (i / 2) % 5`
//! edge points for odd `i`, 18 boxes) planned with the paper's ellipsoids only, and every region
//! of every plan (route or not) checked by Clarabel against every obstacle, its ellipsoid
//! against its polytope and its seed's centre against the ellipsoid.

use safe_mra::pipeline::plan_problem;
use safe_mra::route::SafeSetKind;
use safe_mra::scenario::{Scenario, from_file};
use safe_mra::testing::{random_field_3d, random_maze_2d};

#[test]
fn every_region_of_the_ellipsoid_suite_is_exact() {
    let (mut planned, mut regions) = (0, 0);
    for i in 0..50usize {
        let mut f = if i % 2 == 0 {
            random_maze_2d(100 + i as u64, 5)
        } else {
            random_field_3d(200 + i as u64, 2 + (i / 2) % 5, 18)
        };
        f.regions.safe_set = Some(SafeSetKind::Ellipsoid);
        let what = format!("suite scene {i}");
        match from_file(f).unwrap() {
            Scenario::D2(p) => {
                if let Ok(plan) = plan_problem(&p) {
                    planned += 1;
                    for (k, r) in plan.regions.iter().enumerate() {
                        crate::common::check_safe_region(
                            &p.scene,
                            r,
                            &format!("{what} region {k}"),
                        );
                    }
                    regions += plan.regions.len();
                }
            }
            Scenario::D3(p) => {
                if let Ok(plan) = plan_problem(&p) {
                    planned += 1;
                    for (k, r) in plan.regions.iter().enumerate() {
                        crate::common::check_safe_region(
                            &p.scene,
                            r,
                            &format!("{what} region {k}"),
                        );
                    }
                    regions += plan.regions.len();
                }
            }
        }
    }
    eprintln!("{planned} of 50 scenes planned with ellipsoids; {regions} regions checked");
    assert!(
        planned >= 49,
        "only {planned} of 50 scenes planned with ellipsoids"
    );
    assert!(regions >= 300, "only {regions} regions");
}
