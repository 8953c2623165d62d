//! End-to-end tests of PNG output: `--png FILE` on `diagram`, `simulate` and `poses`, `--png` on
//! `plan`, `plan MESH` and `demo` (a `NAME-KIND.png` beside each SVG). Each PNG must decode,
//! have its SVG's size, show something, and be that SVG's picture; refused destinations leave
//! no file of the set.

use std::fs;
use std::path::Path;

mod common;
use common::*;

/// A decoded PNG: width, height and RGBA pixels.
struct Image {
    width: u32,
    height: u32,
    rgba: Vec<u8>,
}

fn decode(path: &Path) -> Image {
    let bytes = fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut reader = png::Decoder::new(bytes.as_slice())
        .read_info()
        .unwrap_or_else(|e| panic!("{}: not a PNG: {e}", path.display()));
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(
        (info.color_type, info.bit_depth),
        (png::ColorType::Rgba, png::BitDepth::Eight),
        "{}",
        path.display()
    );
    buf.truncate(info.buffer_size());
    Image {
        width: info.width,
        height: info.height,
        rgba: buf,
    }
}

/// The root element's `width` and `height` of an SVG document, rounded up to whole pixels.
fn svg_size(svg: &str) -> (u32, u32) {
    let start = svg.find("<svg").expect("an <svg> element");
    let tag = &svg[start..start + svg[start..].find('>').unwrap()];
    let attr = |name: &str| -> u32 {
        let at = tag
            .find(&format!(" {name}=\""))
            .unwrap_or_else(|| panic!("no {name} in {tag}"))
            + name.len()
            + 3;
        let v: f64 = tag[at..at + tag[at..].find('"').unwrap()]
            .trim_end_matches("px")
            .parse()
            .unwrap();
        v.ceil() as u32
    };
    (attr("width"), attr("height"))
}

/// The share of pixels that are not white (ink).
fn ink(img: &Image) -> f64 {
    let dark = img
        .rgba
        .chunks(4)
        .filter(|p| p[0] < 200 || p[1] < 200 || p[2] < 200)
        .count();
    dark as f64 / (img.width as f64 * img.height as f64)
}

/// The PNG at `png` is the picture of the SVG at `svg`: its size, opaque, not blank, and the
/// very bytes the render crate draws from that SVG.
fn assert_picture_of(png: &Path, svg: &Path) {
    let text = fs::read_to_string(svg).unwrap();
    let img = decode(png);
    assert_eq!(
        (img.width, img.height),
        svg_size(&text),
        "{}",
        png.display()
    );
    assert!(
        img.rgba.chunks(4).all(|p| p[3] == 255),
        "{}: the pictures paint their own background",
        png.display()
    );
    let k = ink(&img);
    assert!(
        (0.01..0.9).contains(&k),
        "{}: {k:.3} of the pixels inked",
        png.display()
    );
    assert_eq!(
        fs::read(png).unwrap(),
        suregrasp_render::svg_to_png(&text, 1.0).unwrap(),
        "{} is not the picture of {}",
        png.display(),
        svg.display()
    );
}

#[test]
fn diagram_png_is_the_svgs_picture_at_its_size() {
    let dir = tempfile::tempdir().unwrap();
    let (svg, png, json) = (
        dir.path().join("sq.svg"),
        dir.path().join("sq.png"),
        dir.path().join("sq.json"),
    );
    let r = run(&[
        "diagram",
        "squeeze-grasp",
        &example("triangle"),
        "--svg",
        s(&svg),
        "--png",
        s(&png),
        "--json",
        s(&json),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let wrote: Vec<&str> = r.stdout.lines().collect();
    assert_eq!(
        wrote,
        [&svg, &png, &json].map(|p| format!("wrote {}", p.display()))
    );
    assert_picture_of(&png, &svg);
    // --png alone: the same picture, no SVG.
    let alone = dir.path().join("alone.png");
    let r = run(&[
        "diagram",
        "squeeze-grasp",
        &example("triangle"),
        "--png",
        s(&alone),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_eq!(fs::read(&alone).unwrap(), fs::read(&png).unwrap());
    assert_eq!(
        listing(dir.path()),
        ["alone.png", "sq.json", "sq.png", "sq.svg"]
    );
}

#[test]
fn plan_png_writes_a_png_beside_each_svg() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let r = run(&["plan", &example("pentagon"), "--out", s(&out), "--png"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let files = listing(&out);
    assert_eq!(files.len(), 18, "{files:?}");
    let svgs: Vec<&String> = files.iter().filter(|f| f.ends_with(".svg")).collect();
    assert_eq!(svgs.len(), 6);
    for f in svgs {
        let png = out.join(f.replace(".svg", ".png"));
        // Each PNG's line right after its SVG's.
        let line = format!("wrote {}\nwrote {}", out.join(f).display(), png.display());
        assert!(r.stdout.contains(&line), "{line} in {}", r.stdout);
        assert_picture_of(&png, &out.join(f));
    }
    // Without --png, none.
    let plain = dir.path().join("plain");
    let r = run(&["plan", &example("pentagon"), "--out", s(&plain)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert!(!listing(&plain).iter().any(|f| f.ends_with(".png")));
}

#[test]
fn simulate_png_is_the_snapshot_picture() {
    let dir = tempfile::tempdir().unwrap();
    let (svg, png) = (dir.path().join("push.svg"), dir.path().join("push.png"));
    let r = run(&[
        "simulate",
        &example("triangle"),
        "--motion",
        "push",
        "--phi",
        "100",
        "--delta",
        "90",
        "--svg",
        s(&svg),
        "--png",
        s(&png),
    ]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_picture_of(&png, &svg);
}

#[test]
fn mesh_poses_and_plans_draw_pngs() {
    let dir = tempfile::tempdir().unwrap();
    let mesh = parts_dir().join("meshes/wedge.stl");
    let (svg, png) = (dir.path().join("poses.svg"), dir.path().join("poses.png"));
    let r = run(&["poses", s(&mesh), "--svg", s(&svg), "--png", s(&png)]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    assert_picture_of(&png, &svg);
    let out = dir.path().join("out");
    let r = run(&["plan", s(&mesh), "--mu", "0.3", "--out", s(&out), "--png"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let files = listing(&out);
    let svgs: Vec<&String> = files.iter().filter(|f| f.ends_with(".svg")).collect();
    let pngs = files.iter().filter(|f| f.ends_with(".png")).count();
    assert!(svgs.len() > 6, "{files:?}");
    assert_eq!(pngs, svgs.len(), "{files:?}");
    for f in svgs {
        assert_picture_of(&out.join(f.replace(".svg", ".png")), &out.join(f));
    }
}

#[test]
fn demo_png_adds_one_png_per_svg() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("demo");
    let r = run(&["demo", "--out", s(&out), "--png"]);
    assert_eq!(r.code, 0, "{}", r.stderr);
    let files = listing(&out);
    let svgs: Vec<&String> = files.iter().filter(|f| f.ends_with(".svg")).collect();
    let others = files.len() - 2 * svgs.len();
    // Without --png the demo writes its SVGs and JSONs (cli.rs counts them); with it, one PNG
    // more per SVG and nothing else.
    let plain = run(&["demo", "--out", s(&dir.path().join("plain"))]);
    assert_eq!(plain.code, 0, "{}", plain.stderr);
    assert_eq!(
        listing(&dir.path().join("plain")).len(),
        files.len() - svgs.len()
    );
    assert!(others > 0);
    for f in &svgs {
        let png = out.join(f.replace(".svg", ".png"));
        let img = decode(&png);
        let svg = fs::read_to_string(out.join(f)).unwrap();
        assert_eq!((img.width, img.height), svg_size(&svg), "{f}");
    }
}

#[test]
fn bad_png_destinations_are_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let tri = example("triangle");
    let before = fs::read(&tri).unwrap();
    let a = dir.path().join("a.png");
    let dot_a = dir.path().join(".").join("a.png");
    // Two flags naming one file, also spelled differently: bad input (2), nothing written.
    for (svg, png) in [(&a, &a), (&a, &dot_a)] {
        let r = run(&[
            "diagram",
            "push-stability",
            &tri,
            "--svg",
            s(svg),
            "--png",
            s(png),
        ]);
        assert_eq!(r.code, 2, "{}", r.stderr);
        assert!(
            r.stderr
                .starts_with("error: --svg and --png name the same file: "),
            "{}",
            r.stderr
        );
        assert!(listing(dir.path()).is_empty());
    }
    let r = run(&[
        "simulate",
        &tri,
        "--motion",
        "push",
        "--phi",
        "0",
        "--delta",
        "90",
        "--svg",
        s(&a),
        "--png",
        s(&a),
    ]);
    assert_eq!(r.code, 2, "{}", r.stderr);
    assert!(r.stderr.contains("name the same file"), "{}", r.stderr);
    // The part file itself: bad input (2), the part untouched.
    for cmd in [
        &["diagram", "push-stability", &tri, "--png", &tri][..],
        &[
            "simulate", &tri, "--motion", "push", "--phi", "0", "--delta", "90", "--png", &tri,
        ],
    ] {
        let r = run(cmd);
        assert_eq!(r.code, 2, "{}", r.stderr);
        assert!(r.stderr.contains("that is the part file"), "{}", r.stderr);
        assert_eq!(fs::read(&tri).unwrap(), before);
    }
    // A folder that does not exist, or a folder in the file's place: a write failure (1, as
    // for --svg), and the SVG of the same set is not written either.
    let folder = dir.path().join("folder");
    fs::create_dir(&folder).unwrap();
    let svg = dir.path().join("d.svg");
    for png in [dir.path().join("missing/d.png"), folder.clone()] {
        let r = run(&[
            "diagram",
            "push-stability",
            &tri,
            "--svg",
            s(&svg),
            "--png",
            s(&png),
        ]);
        assert_eq!(r.code, 1, "{}", r.stderr);
        assert!(
            r.stderr
                .starts_with(&format!("error: cannot write {}", png.display())),
            "{}",
            r.stderr
        );
        assert_eq!(listing(dir.path()), ["folder"]);
        assert!(listing(&folder).is_empty());
    }
}
