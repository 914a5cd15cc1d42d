//! `tyre report` in a real browser: headless Chromium loads the page from `file://` (no
//! server, no network), and
//! 1. the DOM after a virtual-time budget (`--dump-dom`) shows the viewer's status `ok: …`
//!    (set after the embedded GLB was parsed by three.js and drawn with WebGL/SwiftShader), the
//!    triangle count of the model, no error caught by `window.onerror` /
//!    `unhandledrejection`, no `console.error`, and no "Uncaught" in Chromium's log;
//! 2. a screenshot of the whole page (`--screenshot`, PNG decoded with `png`) shows the 3D
//!    canvas drawn (not the uniform background; the model's purple colour-map pixels and the
//!    red contact tint), the colour bar drawn (the map's dark and bright ends), and the first
//!    plot drawn (dark axis/text pixels and the blue series);
//! 3. two screenshots with a known camera (`?camera=side`: along the axle at the wheel centre,
//!    the undeformed tread circle spanning [`SIDE_FILL`] of the canvas height), one of them with
//!    the tyre hidden (`&hide=tyre`, the ground grid alone): the pixels that differ are the
//!    tyre's silhouette, which must be a ring with a hole at the expected place and size (not
//!    the grid, which the hidden render shows too), with the red contact tint at its bottom and
//!    nowhere in its upper half.
//!
//! Chromium's log (stderr, with the page's console) of every pass and the screenshots are kept
//! under `target/tmp/report_browser/`; a failing test prints that path.
//!
//! Without Chromium the test is skipped with a message, unless `CI` is set: then it fails
//! (`.ci/run` installs the `chromium` package).

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{tyre, Png, TempDir};
use scraper::{Html, Selector};
use tyre::Tyre;

/// Canvas background of the viewer (viewer.js BACKGROUND).
const VIEW_BACKGROUND: [u8; 3] = [0xf2, 0xf4, 0xf7];
/// Width of the browser window, px (device scale factor 1).
const WIDTH: u32 = 1200;
/// Share of the canvas height the undeformed tread circle spans in `?camera=side`
/// (viewer.js SIDE_FILL).
const SIDE_FILL: f64 = 0.7;
/// Where the logs and screenshots are kept.
const ARTEFACTS: &str = concat!(env!("CARGO_TARGET_TMPDIR"), "/report_browser");

/// Prints where the artefacts are when the test fails.
struct OnFailure;

impl Drop for OnFailure {
    fn drop(&mut self) {
        if std::thread::panicking() {
            eprintln!("report_browser: Chromium's logs and the screenshots are in {ARTEFACTS}/");
        }
    }
}

fn find_chromium() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("TYRE_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    for dir in std::env::split_paths(&path) {
        for name in ["chromium", "chromium-browser", "google-chrome"] {
            let p = dir.join(name);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// Runs Chromium headless on `url` with `extra` flags and a fresh profile under `tmp`, keeps
/// its stderr as `ARTEFACTS/{pass}.log`; returns (stdout, stderr).
fn chromium(exe: &Path, tmp: &Path, pass: &str, extra: &[String], url: &str) -> (String, String) {
    let profile = tmp.join(format!("profile-{pass}"));
    let mut cmd = Command::new(exe);
    cmd.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--use-angle=swiftshader",
        "--enable-unsafe-swiftshader",
        "--force-device-scale-factor=1",
        "--hide-scrollbars",
        "--enable-logging=stderr",
        "--v=0",
        "--virtual-time-budget=10000",
    ])
    .arg(format!("--user-data-dir={}", profile.display()))
    .args(extra)
    .arg(url)
    .stdin(Stdio::null())
    .stdout(Stdio::piped())
    .stderr(Stdio::piped());
    let mut child = cmd.spawn().expect("start chromium");
    let (mut out, mut err) = (child.stdout.take().unwrap(), child.stderr.take().unwrap());
    let out_t = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut out, &mut s).ok();
        s
    });
    let err_t = std::thread::spawn(move || {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut err, &mut s).ok();
        s
    });
    let deadline = Instant::now() + Duration::from_secs(180);
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let (o, e) = (out_t.join().unwrap(), err_t.join().unwrap());
            let log = Path::new(ARTEFACTS).join(format!("{pass}.log"));
            std::fs::write(&log, &e).expect("write the log");
            assert!(
                status.success(),
                "chromium failed ({status}), log {}:\n{e}",
                log.display()
            );
            return (o, e);
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("chromium did not finish within 180 s");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// `x,y,w,h` → numbers.
fn rect(s: &str) -> [u32; 4] {
    let v: Vec<u32> = s.split(',').map(|x| x.trim().parse().unwrap()).collect();
    [v[0], v[1], v[2], v[3]]
}

fn distance(a: [u8; 3], b: [u8; 3]) -> u32 {
    (0..3)
        .map(|c| (a[c] as i32 - b[c] as i32).unsigned_abs())
        .sum()
}

#[test]
fn report_page_draws_in_headless_chromium() {
    let Some(exe) = find_chromium() else {
        if std::env::var_os("CI").is_some_and(|v| !v.is_empty()) {
            panic!("CI is set but chromium is not installed (`.ci/run` installs the Debian package `chromium`)");
        }
        eprintln!("SKIPPED report_page_draws_in_headless_chromium: chromium is not installed (apt-get install chromium; required when CI is set)");
        return;
    };
    let _note = OnFailure;
    std::fs::create_dir_all(ARTEFACTS).unwrap();
    let dir = TempDir::new();
    let page = dir.0.join("report.html");
    tyre()
        .arg("report")
        .arg("--html")
        .arg(&page)
        .assert()
        .success();
    let url = format!("file://{}", page.display());

    // 1. The DOM after the page ran.
    let (dom, log) = chromium(
        &exe,
        &dir.0,
        "dom",
        &[format!("--window-size={WIDTH},2400"), "--dump-dom".into()],
        &url,
    );
    assert!(
        !log.contains("Uncaught"),
        "uncaught error in the page:\n{log}"
    );
    let doc = Html::parse_document(&dom);
    let status = doc
        .select(&Selector::parse("#status").unwrap())
        .next()
        .expect("#status in the DOM");
    let text: String = status.text().collect();
    let attr = |k: &str| status.value().attr(k);
    assert!(text.starts_with("ok: "), "viewer status: {text}\n{log}");
    assert_eq!(attr("data-errors"), None, "{text}");
    assert_eq!(
        attr("data-console-errors"),
        None,
        "console.error was called:\n{log}"
    );
    // Deformed (free + contact primitives) and undeformed meshes, 180 × 21 points each.
    assert_eq!(attr("data-triangles"), Some("14400"), "{text}");
    let canvas = rect(attr("data-canvas-rect").unwrap());
    let drawn: u32 = attr("data-drawn-pixels").unwrap().parse().unwrap();
    let area = canvas[2] * canvas[3];
    assert!(
        drawn > area / 20 && drawn < area,
        "WebGL drew {drawn} of {area} pixels"
    );
    let plots: Vec<[u32; 4]> = attr("data-plot-rects")
        .unwrap()
        .split(';')
        .map(rect)
        .collect();
    // The four steady-state plots and the simulation's time history.
    assert_eq!(plots.len(), 5);
    let height: u32 = attr("data-page-height").unwrap().parse().unwrap();

    let bar = rect(attr("data-colour-bar-rect").expect("a colour bar"));
    assert!(bar[2] > 100 && bar[3] > 8, "colour bar {bar:?}");

    // 2. A screenshot of the whole page.
    let shot = Path::new(ARTEFACTS).join("page.png");
    let height = height.clamp(2400, 16_000);
    chromium(
        &exe,
        &dir.0,
        "page",
        &[
            format!("--window-size={WIDTH},{height}"),
            format!("--screenshot={}", shot.display()),
        ],
        &url,
    );
    let img = Png::read_expanded(&shot);
    assert_eq!((img.width, img.height), (WIDTH, height));

    // The 3D canvas: not the uniform background, with the model's colours.
    let view = img.region(canvas);
    let n = view.len() as u32;
    let not_background = view
        .iter()
        .filter(|p| distance(**p, VIEW_BACKGROUND) > 24)
        .count() as u32;
    // Dark end of the colour map (purple: red and blue above green) and the contact tint.
    let purple = view
        .iter()
        .filter(|p| p[0] as i32 > p[1] as i32 + 20 && p[2] as i32 > p[1] as i32 + 20)
        .count() as u32;
    let reddish = view
        .iter()
        .filter(|p| p[0] as i32 > p[1] as i32 + 40 && p[0] as i32 > p[2] as i32 + 15)
        .count() as u32;
    eprintln!(
        "3D canvas {canvas:?}: {not_background} of {n} pixels not background, {purple} purple, {reddish} red"
    );
    assert!(not_background > n / 20, "{not_background} of {n}");
    assert!(purple > n / 50, "model colours: {purple} of {n}");
    assert!(reddish > 50, "contact tint: {reddish}");

    // The colour bar: the map from its dark (purple) to its bright (yellow) end.
    let strip = |x0: u32| -> Vec<[u8; 3]> {
        (x0..x0 + 4)
            .map(|x| img.pixel(x, bar[1] + bar[3] / 2))
            .collect()
    };
    let (dark, bright) = (strip(bar[0] + 3), strip(bar[0] + bar[2] - 7));
    eprintln!(
        "colour bar {bar:?}: left {:?}, right {:?}",
        dark[0], bright[0]
    );
    assert!(
        dark.iter()
            .all(|p| p[0] as i32 > p[1] as i32 + 40 && p[2] as i32 > p[1] as i32 + 40),
        "dark end {dark:?}"
    );
    assert!(
        bright
            .iter()
            .all(|p| p[0] > 200 && p[1] > 200 && p[2] < 140),
        "bright end {bright:?}"
    );

    // The first plot (lateral force) and the simulation's time history (the last): dark axis
    // and text pixels, the blue series, a white background.
    for rect in [plots[0], plots[4]] {
        let plot = img.region(rect);
        let dark = plot.iter().filter(|p| p.iter().all(|c| *c < 90)).count();
        let blue = plot
            .iter()
            .filter(|p| distance(**p, [0, 114, 178]) < 60)
            .count();
        let white = plot.iter().filter(|p| p.iter().all(|c| *c > 245)).count();
        eprintln!(
            "plot {rect:?}: {dark} dark, {blue} blue, {white} white of {}",
            plot.len()
        );
        assert!(dark > 2000, "{rect:?}: axes and text: {dark}");
        assert!(blue > 500, "{rect:?}: series: {blue}");
        assert!(white > plot.len() / 2, "{rect:?}: background: {white}");
    }

    // 3. The known camera, with and without the tyre.
    let side = |pass: &str, query: &str| {
        let shot = Path::new(ARTEFACTS).join(format!("{pass}.png"));
        chromium(
            &exe,
            &dir.0,
            pass,
            &[
                format!("--window-size={WIDTH},{}", canvas[1] + canvas[3] + 40),
                format!("--screenshot={}", shot.display()),
            ],
            &format!("{url}?{query}"),
        );
        Png::read_expanded(&shot)
    };
    let with = side("side", "camera=side");
    let without = side("side-hidden", "camera=side&hide=tyre");
    // The drawing area: the canvas inside its 1 px border.
    let [w, h] = [canvas[2] - 2, canvas[3] - 2];
    let area = |img: &Png| -> Vec<[u8; 3]> {
        (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| img.pixel(canvas[0] + 1 + x, canvas[1] + 1 + y))
            .collect()
    };
    let (a, b) = (area(&with), area(&without));
    let tyre_px: Vec<bool> = a
        .iter()
        .zip(&b)
        .map(|(p, q)| distance(*p, *q) > 30)
        .collect();
    let at = |x: f64, y: f64| -> bool {
        let (x, y) = (x.round() as u32, y.round() as u32);
        x < w && y < h && tyre_px[(y * w + x) as usize]
    };
    // The grid is there without the tyre (lines darker than the background, below the wheel).
    let grid = b
        .iter()
        .filter(|p| distance(**p, VIEW_BACKGROUND) > 30)
        .count();
    assert!(
        grid > 2000,
        "the hidden render shows the grid: {grid} pixels"
    );

    // Expected: the wheel centre at the canvas centre, the tread circle of radius
    // SIDE_FILL·h/2, the bead circle of radius (bead radius / tread radius) times that.
    let geometry = *Tyre::preset("passenger").unwrap().geometry();
    let (cx, cy) = (w as f64 / 2.0, h as f64 / 2.0);
    let r_tread = SIDE_FILL * h as f64 / 2.0;
    let r_bead = r_tread * geometry.bead_radius() / geometry.tread_radius();
    let (mut x0, mut x1, mut y0, mut y1, mut count) = (w, 0, h, 0, 0u32);
    for y in 0..h {
        for x in 0..w {
            if tyre_px[(y * w + x) as usize] {
                (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
                count += 1;
            }
        }
    }
    assert!(
        count > 1000,
        "no tyre drawn in the side view: {count} pixels differ"
    );
    let (bw, bh) = ((x1 - x0 + 1) as f64, (y1 - y0 + 1) as f64);
    eprintln!(
        "side view: silhouette {count} px, box x {x0}..{x1}, y {y0}..{y1} ({bw} × {bh}); \
         expected centre ({cx}, {cy}), tread radius {r_tread:.1} px, bead radius {r_bead:.1} px"
    );
    // Centred on the axle, its top at the tread circle, as wide as the tread circle (the
    // near tread is a little closer to the camera than the centre plane: up to 6 % larger),
    // as high as wide (the transparent undeformed tyre completes the circle the deformed one
    // flattens at the contact).
    assert!(
        ((x0 + x1) as f64 / 2.0 - cx).abs() < 0.02 * w as f64,
        "centred: {x0}..{x1}"
    );
    assert!(
        (y0 as f64 - (cy - r_tread)).abs() < 0.06 * r_tread,
        "top {y0} vs {}",
        cy - r_tread
    );
    assert!(
        bw / (2.0 * r_tread) > 0.97 && bw / (2.0 * r_tread) < 1.08,
        "width {bw} vs {}",
        2.0 * r_tread
    );
    assert!((bw / bh - 1.0).abs() < 0.04, "aspect {}", bw / bh);
    // A ring with a hole: sample circles around the centre.
    let share = |radius: f64, from_deg: f64, to_deg: f64| {
        let n = 360;
        let hits = (0..n)
            .filter(|k| {
                let t = (from_deg + (to_deg - from_deg) * *k as f64 / n as f64).to_radians();
                at(cx + radius * t.cos(), cy - radius * t.sin())
            })
            .count();
        hits as f64 / n as f64
    };
    for f in [0.2, 0.5, 0.8] {
        let s = share(f * r_bead, 0.0, 360.0);
        assert!(s < 0.02, "the hole at {f} × the bead radius: {s}");
    }
    for f in [0.25, 0.5, 0.75] {
        let r = r_bead + f * (r_tread - r_bead);
        let s = share(r, 0.0, 360.0);
        assert!(s > 0.97, "the ring at {r:.1} px: {s}");
    }
    // Nothing around it above the ground (the upper half, 10 % outside the tread circle).
    let s = share(1.1 * r_tread, 0.0, 180.0);
    assert!(s < 0.02, "outside the tread circle: {s}");

    // The contact patch: red tint at the bottom of the ring, none in its upper half.
    let red = |p: &[u8; 3]| p[0] as i32 > p[1] as i32 + 40 && p[0] as i32 > p[2] as i32 + 15;
    let (mut bottom, mut top) = (0, 0);
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) as usize;
            if !(tyre_px[i] && red(&a[i])) {
                continue;
            }
            let (dx, dy) = (x as f64 - cx, y as f64 - cy);
            if dy < 0.0 {
                top += 1;
            } else if dx.abs() < 0.3 * r_tread && dy > 0.8 * r_bead {
                bottom += 1;
            }
        }
    }
    eprintln!("contact tint: {bottom} px at the bottom, {top} in the upper half");
    assert!(bottom > 300, "contact patch at the bottom: {bottom}");
    assert_eq!(top, 0, "red in the upper half");
}
