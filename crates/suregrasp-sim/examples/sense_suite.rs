//! Rotation-sense experiment (how the inertia settings were chosen): random single-vertex
//! pushes of the triangle (0,0), (0.10,0), (0.03,0.06) m with COF (0.06,0.015) and finger mu
//! 0.25; the observed sense (sign of the part's yaw 10 mm of normal travel after first contact,
//! counted when |yaw| > 0.2 degrees) against Mason's voting rule, for several inertia
//! settings. A miss is a wrong sense, or an undecided one (|yaw| <= 0.2) with a margin of 2
//! degrees or more; margin = smallest angle between a ray and the direction to the COF.
//!
//! `cargo run --release -p suregrasp-sim --example sense_suite -- [N] [TABLE_MU]`
use suregrasp_sim::world::{FingerSpec, Pose2, Scene, SimPart};
use suregrasp_sim::Settings;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
fn dir(deg: f64) -> [f64; 2] {
    let r = deg.to_radians();
    [r.cos(), r.sin()]
}

/// (predicted sense +1 CCW / -1 CW, margin degrees)
fn mason(v: [f64; 2], cof: [f64; 2], normal: f64, push: f64, mu: f64) -> (f64, f64) {
    let alpha = mu.atan().to_degrees();
    let c = [cof[0] - v[0], cof[1] - v[1]];
    let cdeg = c[1].atan2(c[0]).to_degrees();
    let mut votes = 0.0;
    let mut margin = f64::INFINITY;
    for ray in [normal - alpha, normal + alpha, push] {
        // torque of a force along `ray` at v about the COF: (v - cof) x F = -c x F
        let t = -cross(c, dir(ray));
        votes += t.signum();
        let mut d = (ray - cdeg).rem_euclid(360.0);
        if d > 180.0 {
            d = 360.0 - d;
        }
        margin = margin.min(d);
    }
    (votes.signum(), margin)
}

fn observe(settings: &Settings, v: [f64; 2], normal: f64, push: f64, table_mu: f64) -> f64 {
    let part = SimPart {
        vertices: vec![[0.0, 0.0], [0.10, 0.0], [0.03, 0.06]],
        cof: [0.06, 0.015],
    };
    let n = dir(normal);
    let p = dir(push);
    let gap = 0.001;
    let finger = FingerSpec {
        dir: [n[1], -n[0]],
        face_point: [v[0] - gap * n[0], v[1] - gap * n[1]],
        half_length: 0.25,
        velocity: [settings.finger_speed * p[0], settings.finger_speed * p[1]],
    };
    let mut scene = Scene::new(
        &part,
        Pose2 {
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
        },
        &[finger],
        0.25,
        table_mu,
        settings,
    );
    for _ in 0..60 {
        scene.step();
    }
    let start = scene.finger_face_point(0);
    scene.start_fingers();
    let travel = |s: &Scene| {
        let f = s.finger_face_point(0);
        (f[0] - start[0]) * n[0] + (f[1] - start[1]) * n[1]
    };
    while travel(&scene) < gap + 0.010 {
        scene.step();
    }
    scene.part_state().pose.yaw.to_degrees()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let count: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(100);
    let table_mu: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0.3);
    let verts = [[0.0, 0.0], [0.10, 0.0], [0.03, 0.06]];
    // For each vertex, the finger normal lies strictly between the inward normals of its two
    // edges (so the finger first touches that vertex); the push within 80 degrees of it.
    let mut cases = Vec::new();
    let mut rng = Rng(7);
    while cases.len() < count {
        let k = (rng.next() * 3.0) as usize % 3;
        let v: [f64; 2] = verts[k];
        let a = verts[(k + 2) % 3];
        let b = verts[(k + 1) % 3];
        // Inward normals of the two edges at v: the finger normal lies between them.
        let e_in = [v[0] - a[0], v[1] - a[1]];
        let e_out = [b[0] - v[0], b[1] - v[1]];
        let n1 = [-e_in[1], e_in[0]];
        let n2 = [-e_out[1], e_out[0]];
        let h1 = n1[1].atan2(n1[0]).to_degrees();
        let mut h2 = n2[1].atan2(n2[0]).to_degrees();
        while h2 < h1 {
            h2 += 360.0;
        }
        if h2 - h1 < 6.0 {
            continue;
        }
        let normal = h1 + 3.0 + rng.next() * (h2 - h1 - 6.0);
        let push = normal - 80.0 + rng.next() * 160.0;
        cases.push((v, normal, push));
    }
    let mut configs: Vec<(String, Settings)> = Vec::new();
    for (y, t) in [
        (1.0, 1.0),
        (10.0, 1.0),
        (10.0, 10.0),
        (30.0, 10.0),
        (100.0, 1.0),
        (100.0, 10.0),
        (300.0, 30.0),
    ] {
        configs.push((
            format!("yaw x{y} tilt x{t}"),
            Settings {
                yaw_inertia_factor: y,
                tilt_inertia_factor: t,
                ..Settings::default()
            },
        ));
    }
    for (name, s) in &configs {
        let t = std::time::Instant::now();
        let (mut ok, mut small, mut bad) = (0, 0, Vec::new());
        for &(v, normal, push) in &cases {
            let (pred, margin) = mason(v, [0.06, 0.015], normal, push, 0.25);
            let yaw = observe(s, v, normal, push, table_mu);
            if yaw.abs() <= 0.2 {
                small += 1;
                if margin >= 2.0 {
                    bad.push((margin, yaw, v, normal, push));
                }
            } else if yaw.signum() == pred {
                ok += 1;
            } else {
                bad.push((margin, yaw, v, normal, push));
            }
        }
        bad.sort_by(|a, b| b.0.total_cmp(&a.0));
        println!(
            "{name:>18}: agree {ok}/{count}, |yaw|<=0.2: {small}, misses {}: margins {:?}  ({:.1?})",
            bad.len(),
            bad.iter().map(|b| format!("{:.1}({:+.2})", b.0, b.1)).collect::<Vec<_>>(),
            t.elapsed()
        );
    }
}
