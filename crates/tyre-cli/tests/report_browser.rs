//! `tyre report` in a real browser: headless Chromium loads the page from `file://` (no
//! server, no network), and
//! 1. the DOM after a virtual-time budget (`--dump-dom`) shows the viewer's status `ok: …`
//!    (set after the embedded GLB was parsed by three.js and drawn with WebGL/SwiftShader), the
//!    triangle count of the model, no error caught by `window.onerror` /
//!    `unhandledrejection`, no `console.error`, and no "Uncaught" in Chromium's log;
//! 2. a screenshot of the whole page (`--screenshot`, PNG decoded with `png`) shows the 3D
//!    canvas drawn (not the uniform background; the model's purple colour-map pixels and the
//!    red contact tint) and the first plot drawn (dark axis/text pixels and the blue series).
//!
//! Without Chromium the test is skipped with a message, unless `CI` is set: then it fails
//! (`.ci/run` installs the `chromium` package).

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use common::{tyre, Png, TempDir};
use scraper::{Html, Selector};

/// Canvas background of the viewer (viewer.js BACKGROUND).
const VIEW_BACKGROUND: [u8; 3] = [0xf2, 0xf4, 0xf7];
/// Width of the browser window, px (device scale factor 1).
const WIDTH: u32 = 1200;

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

/// Runs Chromium headless on `url` with `extra` flags; returns (stdout, stderr).
fn chromium(exe: &Path, profile: &Path, extra: &[String], url: &str) -> (String, String) {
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
            assert!(status.success(), "chromium failed ({status}):\n{e}");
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
        &dir.0.join("profile-dom"),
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

    // 2. A screenshot of the whole page.
    let shot = dir.0.join("shot.png");
    let height = height.clamp(2400, 16_000);
    chromium(
        &exe,
        &dir.0.join("profile-shot"),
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
}
