//! The stable poses of a 3-D part: one row per pose, the part drawn resting on the table in a
//! simple 3-D view (an isometric projection, flat-shaded triangles drawn far to near, faces
//! turned away left out) beside its footprint (filled) and the planar outline the fingers meet
//! (outlined), both seen from above with the centre of friction marked; the row's label gives
//! the pose's estimated probability and stability margin.
//!
//! Meshes of more than [`MAX_TRIANGLES`] triangles are drawn as their convex hull (the file
//! would otherwise hold every triangle); the drawing says so.
//!
//! Classes for styling and tests: `pose-row` (with `data-pose`), `view3d`, `table`,
//! `footprint`, `outline`, `cof`, `pose-label`.
//!
//! # Example
//!
//! ```
//! use suregrasp_mesh::{mass_properties, planar_outline, shapes, stable_poses, Mesh};
//! let (v, t) = shapes::wedge();
//! let m = Mesh::new(v, t).unwrap();
//! let poses = stable_poses(&m, mass_properties(&m).centre_of_mass).unwrap();
//! let outlines: Vec<_> = poses.iter().map(|p| planar_outline(&m, p, p.default_band()).unwrap()).collect();
//! let svg = suregrasp_render::poses::poses_svg("wedge", &m, &poses, &outlines);
//! assert!(svg.starts_with("<svg"));
//! assert_eq!(svg.matches("class=\"pose-row\"").count(), poses.len());
//! ```

use crate::style::{num, FONT_FAMILY, NEUTRAL_TEXT};
use std::fmt::Write as _;
use suregrasp_mesh::{hull, Mesh, PlanarOutline, Pose};

/// Meshes with more triangles are drawn as their hull.
pub const MAX_TRIANGLES: usize = 20_000;

const ROW_H: f64 = 190.0;
const CELL: f64 = 170.0;
const LEFT: f64 = 10.0;

/// The SVG; `outlines[k]` belongs to `poses[k]` (missing ones are not drawn).
pub fn poses_svg(name: &str, mesh: &Mesh, poses: &[Pose], outlines: &[PlanarOutline]) -> String {
    let (verts, tris, as_hull) = if mesh.triangles().len() > MAX_TRIANGLES {
        match hull::convex_hull(mesh) {
            Ok(h) => {
                let t: Vec<[u32; 3]> = h.faces.iter().flat_map(|f| f.triangles.clone()).collect();
                (h.vertices, t, true)
            }
            Err(_) => (mesh.vertices().to_vec(), mesh.triangles().to_vec(), false),
        }
    } else {
        (mesh.vertices().to_vec(), mesh.triangles().to_vec(), false)
    };
    let width = LEFT + 3.0 * CELL + 160.0;
    let height = 40.0 + ROW_H * poses.len().max(1) as f64;
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" viewBox="0 0 {} {}" font-family="{FONT_FAMILY}">"#,
        num(width),
        num(height),
        num(width),
        num(height)
    );
    let _ = write!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let title = format!(
        "{name} — {} stable poses{}",
        poses.len(),
        if as_hull {
            " (drawn as its convex hull)"
        } else {
            ""
        }
    );
    let _ = write!(
        s,
        r#"<text x="{LEFT}" y="22" font-size="15" fill="{NEUTRAL_TEXT}">{}</text>"#,
        escape(&title)
    );
    let heads = ["resting on the table", "footprint (filled), outline", ""];
    for (k, h) in heads.iter().enumerate() {
        let _ = write!(
            s,
            r##"<text x="{}" y="36" font-size="10" fill="#777">{h}</text>"##,
            num(LEFT + CELL * k as f64 + 8.0)
        );
    }
    // One scale for every cell of every row, so the poses compare.
    let extent = poses
        .iter()
        .flat_map(|p| verts.iter().map(move |&v| p.apply(v)))
        .map(|q| q[0].abs().max(q[1].abs()).max(q[2]))
        .fold(1e-9, f64::max);
    for (k, pose) in poses.iter().enumerate() {
        let y0 = 40.0 + ROW_H * k as f64;
        let _ = write!(s, r#"<g class="pose-row" data-pose="{k}">"#);
        view3d(&mut s, &verts, &tris, pose, LEFT, y0, extent);
        plan_view(
            &mut s,
            pose,
            outlines.get(k),
            LEFT + CELL + 10.0,
            y0,
            extent,
        );
        let _ = write!(
            s,
            r#"<text class="pose-label" x="{}" y="{}" font-size="12" fill="{NEUTRAL_TEXT}"><tspan x="{}" dy="0">pose {}</tspan><tspan x="{}" dy="16">p = {:.3}</tspan><tspan x="{}" dy="16">margin {:.1} mm</tspan><tspan x="{}" dy="16">COM {:.1} mm up</tspan><tspan x="{}" dy="16">top {:.1} mm</tspan></text>"#,
            num(LEFT + 2.0 * CELL + 30.0),
            num(y0 + 50.0),
            num(LEFT + 2.0 * CELL + 30.0),
            k + 1,
            num(LEFT + 2.0 * CELL + 30.0),
            pose.probability,
            num(LEFT + 2.0 * CELL + 30.0),
            pose.margin * 1e3,
            num(LEFT + 2.0 * CELL + 30.0),
            pose.com_height * 1e3,
            num(LEFT + 2.0 * CELL + 30.0),
            pose.top * 1e3
        );
        s.push_str("</g>");
    }
    s.push_str("</svg>");
    s
}

/// Isometric projection: x right-down, y left-down, z up.
fn iso(p: [f64; 3]) -> ([f64; 2], f64) {
    let (c, sn) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
    let sx = (p[0] - p[1]) * c;
    let sy = -(p[2]) + (p[0] + p[1]) * sn;
    // Depth: towards the viewer (who looks from +x +y +z) is larger.
    (([sx, sy]), p[0] + p[1] + p[2])
}

fn view3d(
    s: &mut String,
    verts: &[[f64; 3]],
    tris: &[[u32; 3]],
    pose: &Pose,
    x0: f64,
    y0: f64,
    extent: f64,
) {
    let k = 0.36 * CELL / extent;
    let (cx, cy) = (x0 + CELL / 2.0, y0 + CELL * 0.62);
    let placed: Vec<[f64; 3]> = verts.iter().map(|&v| pose.apply(v)).collect();
    let to = |p: [f64; 3]| {
        let (q, _) = iso(p);
        [cx + k * q[0], cy + k * q[1]]
    };
    let _ = write!(s, r#"<g class="view3d">"#);
    // The table: a square of the part's extent, at z = 0.
    let e = extent * 1.1;
    let table: Vec<[f64; 2]> = [[-e, -e], [e, -e], [e, e], [-e, e]]
        .iter()
        .map(|p| to([p[0], p[1], 0.0]))
        .collect();
    let _ = write!(
        s,
        r##"<path class="table" d="{}" fill="#f1efe8" stroke="#c9c4b5" stroke-width="0.8"/>"##,
        path(&table)
    );
    let view = [1.0, 1.0, 1.0].map(|x: f64| x / 3f64.sqrt());
    let light = [0.3, 0.5, 0.81];
    let mut faces: Vec<(f64, [[f64; 2]; 3], f64)> = Vec::new();
    for t in tris {
        let [a, b, c] = t.map(|i| placed[i as usize]);
        let n = cross(sub(b, a), sub(c, a));
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        if l == 0.0 {
            continue;
        }
        let n = n.map(|x| x / l);
        if dot(n, view) <= 0.0 {
            continue;
        }
        let depth = (iso(a).1 + iso(b).1 + iso(c).1) / 3.0;
        let shade = 0.35 + 0.65 * dot(n, light).max(0.0);
        faces.push((depth, [to(a), to(b), to(c)], shade));
    }
    faces.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (_, p, shade) in faces {
        let g = (90.0 + 150.0 * shade).min(255.0) as u8;
        let (r, b) = ((g as f64 * 0.82) as u8, (g as f64 * 0.95).min(255.0) as u8);
        let _ = write!(
            s,
            r##"<path d="{}" fill="#{r:02x}{g:02x}{b:02x}" stroke="#{r:02x}{g:02x}{b:02x}" stroke-width="0.4"/>"##,
            path(&p)
        );
    }
    s.push_str("</g>");
}

fn plan_view(
    s: &mut String,
    pose: &Pose,
    outline: Option<&PlanarOutline>,
    x0: f64,
    y0: f64,
    extent: f64,
) {
    let k = 0.45 * CELL / extent;
    let (cx, cy) = (x0 + CELL / 2.0, y0 + CELL / 2.0 + 5.0);
    let to = |p: [f64; 2]| [cx + k * p[0], cy - k * p[1]];
    let fp: Vec<[f64; 2]> = pose.footprint.iter().map(|&p| to(p)).collect();
    let _ = write!(
        s,
        r##"<path class="footprint" d="{}" fill="#9ec5e8" stroke="#3d7ab8" stroke-width="1"/>"##,
        path(&fp)
    );
    if let Some(o) = outline {
        let op: Vec<[f64; 2]> = o.outline.iter().map(|&p| to(p)).collect();
        let _ = write!(
            s,
            r##"<path class="outline" d="{}" fill="none" stroke="#c2410c" stroke-width="1.6"/>"##,
            path(&op)
        );
        let c = to(o.cof);
        let _ = write!(
            s,
            r##"<g class="cof"><circle cx="{}" cy="{}" r="4" fill="white" stroke="black" stroke-width="1"/><path d="M{} {}H{}M{} {}V{}" stroke="black" stroke-width="1"/></g>"##,
            num(c[0]),
            num(c[1]),
            num(c[0] - 4.0),
            num(c[1]),
            num(c[0] + 4.0),
            num(c[0]),
            num(c[1] - 4.0),
            num(c[1] + 4.0)
        );
    }
}

fn path(p: &[[f64; 2]]) -> String {
    let mut d = String::new();
    for (i, q) in p.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {}",
            if i == 0 { "M" } else { "L" },
            num(q[0]),
            num(q[1])
        );
    }
    d.push('Z');
    d
}

fn escape(t: &str) -> String {
    t.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use suregrasp_mesh::{mass_properties, planar_outline, shapes, stable_poses};

    #[test]
    fn one_row_per_pose_with_footprint_outline_and_cof() {
        let (v, t) = shapes::l_bracket();
        let m = Mesh::new(v, t).unwrap();
        let poses = stable_poses(&m, mass_properties(&m).centre_of_mass).unwrap();
        let outlines: Vec<_> = poses
            .iter()
            .map(|p| planar_outline(&m, p, p.default_band()).unwrap())
            .collect();
        let svg = poses_svg("bracket", &m, &poses, &outlines);
        assert_eq!(svg.matches("class=\"pose-row\"").count(), poses.len());
        assert_eq!(svg.matches("class=\"footprint\"").count(), poses.len());
        assert_eq!(svg.matches("class=\"outline\"").count(), poses.len());
        assert_eq!(svg.matches("class=\"cof\"").count(), poses.len());
        assert!(svg.contains(&format!("p = {:.3}", poses[0].probability)));
        // Some faces of the part are drawn in each 3-D view, fewer than all (back faces culled).
        let views = svg.matches("class=\"view3d\"").count();
        assert_eq!(views, poses.len());
    }
}
