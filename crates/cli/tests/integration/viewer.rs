//! `view.html` in a real browser: headless Chromium opens the page of a `maze2d` and an `mra3d`
//! run, at two times; the screenshots show the obstacle colour, the arm's pixels move between
//! them, the page animates when opened without a time, and it reports no error. Without
//! Chromium the test says so and passes, unless `SAFE_MRA_REQUIRE_CHROMIUM` is set (as
//! `.ci/run` does), when it fails.

use std::path::{Path, PathBuf};
use std::process::Command;

fn chromium() -> Option<PathBuf> {
    let found = std::env::var_os("SAFE_MRA_CHROMIUM")
        .map(PathBuf::from)
        .or_else(|| {
            ["chromium", "chromium-browser", "google-chrome"]
                .iter()
                .find_map(|n| {
                    let out = Command::new("which").arg(n).output().ok()?;
                    out.status
                        .success()
                        .then(|| PathBuf::from(String::from_utf8_lossy(&out.stdout).trim()))
                })
        });
    if found.is_none() {
        assert!(
            std::env::var_os("SAFE_MRA_REQUIRE_CHROMIUM").is_none(),
            "chromium not found"
        );
        eprintln!("skipped: chromium not found");
    }
    found
}

fn browser(exe: &Path, profile: &Path, args: &[&str], url: &str) -> String {
    browser_for(exe, profile, args, url, 3000)
}

/// Chromium headless with a virtual-time budget of `budget_ms`.
fn browser_for(exe: &Path, profile: &Path, args: &[&str], url: &str, budget_ms: u32) -> String {
    let out = crate::run_ok(
        Command::new(exe)
            .args([
                "--headless",
                "--no-sandbox",
                "--disable-gpu-sandbox",
                "--use-angle=swiftshader",
                "--enable-unsafe-swiftshader",
                "--hide-scrollbars",
                "--window-size=900,700",
            ])
            .arg(format!("--virtual-time-budget={budget_ms}"))
            .arg(format!("--user-data-dir={}", profile.display()))
            .args(args)
            .arg(url),
    );
    String::from_utf8_lossy(&out.stdout).into()
}

/// RGBA pixels of a PNG.
fn pixels(path: &Path) -> (usize, usize, Vec<[u8; 4]>) {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let ch = info.color_type.samples();
    let px = buf[..info.buffer_size()]
        .chunks(ch)
        .map(|c| match ch {
            4 => [c[0], c[1], c[2], c[3]],
            3 => [c[0], c[1], c[2], 255],
            _ => [c[0], c[0], c[0], 255],
        })
        .collect();
    (info.width as usize, info.height as usize, px)
}

fn near(p: [u8; 4], c: [u8; 3], tol: i32) -> bool {
    (0..3).all(|k| (p[k] as i32 - c[k] as i32).abs() <= tol)
}

/// The centroid of the pixels `is` picks and how many there are, in the top `rows` rows.
fn pixels_where(
    w: usize,
    rows: usize,
    px: &[[u8; 4]],
    is: impl Fn(i32, i32, i32) -> bool,
) -> (usize, f64, f64) {
    let (mut n, mut sx, mut sy) = (0usize, 0.0, 0.0);
    for (i, p) in px.iter().enumerate().take(w * rows) {
        if is(p[0] as i32, p[1] as i32, p[2] as i32) {
            n += 1;
            sx += (i % w) as f64;
            sy += (i / w) as f64;
        }
    }
    (n, sx / n.max(1) as f64, sy / n.max(1) as f64)
}

/// The centroid of the arm's pixels (its blue, lit) and how many there are, in the 3D view
/// (the top `rows` rows: not the controls, whose slider is blue too).
fn arm_pixels(w: usize, rows: usize, px: &[[u8; 4]]) -> (usize, f64, f64) {
    pixels_where(w, rows, px, |r, g, b| b > 110 && b > r + 70 && b > g + 35)
}

/// A run of `scenario` (a built-in name or a file) and its page: the run's folder, the page's
/// URL and a browser profile inside the folder.
struct View {
    dir: PathBuf,
    url: String,
    profile: PathBuf,
}

impl View {
    fn of(scenario: &Path, tag: &str) -> View {
        let dir = std::env::temp_dir().join(format!("safe-mra-view-{}-{tag}", std::process::id()));
        crate::run_ok(
            Command::new(env!("CARGO_BIN_EXE_safe-mra"))
                .arg("run")
                .arg(scenario)
                .args(["--no-figures", "--out"])
                .arg(&dir),
        );
        let url = format!("file://{}", dir.join("view.html").display());
        let profile = dir.join("profile");
        View { dir, url, profile }
    }

    /// The page at time `t` with the view options `hash`, screenshot `k`: its pixels.
    fn shot(&self, exe: &Path, k: usize, t: f64, hash: &str) -> (usize, usize, Vec<[u8; 4]>) {
        let shot = self.dir.join(format!("shot{k}.png"));
        browser(
            exe,
            &self.profile,
            &[&format!("--screenshot={}", shot.display())],
            &format!("{}#t={t}&{hash}", self.url),
        );
        pixels(&shot)
    }
}

fn check(scenario: &str, times: [f64; 2]) {
    let Some(exe) = chromium() else { return };
    let view = View::of(Path::new(scenario), scenario);
    let mut arms = Vec::new();
    for (k, &t) in times.iter().enumerate() {
        // only the obstacles and the arm, so that the arm's colour is the arm's
        let (w, h, px) = view.shot(&exe, k, t, "ellipsoids=0&paths=0&transitions=0");
        // the view is the page less the control bar and the 150 px plot
        let rows = h.saturating_sub(240);
        let obstacle = px[..w * rows]
            .iter()
            .filter(|p| near(**p, [0x8c, 0x5a, 0x3c], 6))
            .count();
        assert!(
            obstacle > 500,
            "{scenario} t={t}: {obstacle} obstacle-coloured pixels"
        );
        let arm = arm_pixels(w, rows, &px);
        assert!(arm.0 > 20, "{scenario} t={t}: {} arm pixels", arm.0);
        arms.push(arm);
    }
    let moved = ((arms[0].1 - arms[1].1).powi(2) + (arms[0].2 - arms[1].2).powi(2)).sqrt();
    assert!(
        moved > 10.0,
        "{scenario}: the arm moved {moved} px between the two times"
    );
    // opened without a time it plays; no error reached the page's counter. A loaded machine
    // (CI runs tests in parallel; WebGL is software-rendered) can spend the virtual-time budget
    // on the first frame, so a page that has not advanced yet is given a longer budget before
    // the test fails
    let mut last = String::new();
    for budget in [3000, 10_000, 30_000] {
        let dom = browser_for(&exe, &view.profile, &["--dump-dom"], &view.url, budget);
        let status = dom
            .split("id=\"status\"")
            .nth(1)
            .and_then(|s| s.split('>').next())
            .unwrap_or_else(|| panic!("{scenario}: no status element in {dom:.300}"))
            .to_string();
        let attr = |name: &str| -> usize {
            status
                .split(&format!("{name}=\""))
                .nth(1)
                .and_then(|s| s.split('"').next())
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("{scenario}: {name} missing in {status}"))
        };
        assert_eq!(
            attr("data-errors"),
            0,
            "{scenario}: the page reported errors"
        );
        if attr("data-frames") >= 2 && attr("data-frame") > 0 {
            std::fs::remove_dir_all(&view.dir).ok();
            return;
        }
        last = status;
    }
    panic!("{scenario}: did not animate within 30 s of virtual time: {last}");
}

#[test]
fn maze2d_view_renders_and_animates_in_chromium() {
    check("maze2d", [1.0, 30.0]);
}

#[test]
fn mra3d_view_renders_and_animates_in_chromium() {
    check("mra3d", [0.5, 15.5]);
}

/// The centroid of the moving obstacles' pixels (their magenta, lit) and how many there are.
fn moving_pixels(w: usize, rows: usize, px: &[[u8; 4]]) -> (usize, f64, f64) {
    pixels_where(w, rows, px, |r, g, b| r > 110 && r > g + 70 && b > g + 15)
}

/// The box sliding across the table (issue 24) is drawn where it is at each time: its pixels
/// move between two times, and the page counts one moving obstacle.
#[test]
fn a_moving_obstacle_moves_in_the_view() {
    let Some(exe) = chromium() else { return };
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/moving/mobile_arm_sliding_box.toml");
    let view = View::of(&scenario, "moving");
    let mut seen = Vec::new();
    for (k, t) in [1.0, 6.0].into_iter().enumerate() {
        let hash = "ellipsoids=0&polytopes=0&paths=0&transitions=0";
        let (w, h, px) = view.shot(&exe, k, t, hash);
        let m = moving_pixels(w, h.saturating_sub(240), &px);
        assert!(m.0 > 50, "t={t}: {} moving-obstacle pixels", m.0);
        seen.push(m);
    }
    let moved = ((seen[0].1 - seen[1].1).powi(2) + (seen[0].2 - seen[1].2).powi(2)).sqrt();
    assert!(
        moved > 10.0,
        "the box moved {moved} px between the two times"
    );
    let dom = browser(&exe, &view.profile, &["--dump-dom"], &view.url);
    assert!(dom.contains("data-moving=\"1\""), "{dom:.300}");
    assert!(dom.contains("data-errors=\"0\""));
    std::fs::remove_dir_all(&view.dir).ok();
}
