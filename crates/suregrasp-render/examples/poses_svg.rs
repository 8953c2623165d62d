//! Writes `suregrasp-out/poses-NAME.svg` for each shipped example mesh
//! (`cargo run -p suregrasp-render --example poses_svg`).

use suregrasp_mesh::{mass_properties, planar_outline, shapes, stable_poses, Mesh};

fn main() -> std::io::Result<()> {
    std::fs::create_dir_all("suregrasp-out")?;
    for (name, (v, t)) in shapes::examples() {
        let m = Mesh::new(v, t).expect("a valid example");
        let poses = stable_poses(&m, mass_properties(&m).centre_of_mass).expect("poses");
        let outlines: Vec<_> = poses
            .iter()
            .filter_map(|p| planar_outline(&m, p, p.default_band()).ok())
            .collect();
        let stem = name.split('.').next().unwrap_or(name);
        let svg = suregrasp_render::poses::poses_svg(stem, &m, &poses, &outlines);
        std::fs::write(format!("suregrasp-out/poses-{stem}.svg"), svg)?;
        println!("wrote suregrasp-out/poses-{stem}.svg");
    }
    Ok(())
}
