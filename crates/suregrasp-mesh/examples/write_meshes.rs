//! Writes the example meshes into `parts/meshes/` (run from the workspace root:
//! `cargo run -p suregrasp-mesh --example write_meshes`). `tests/shipped.rs` checks that the
//! shipped files are exactly what this writes.

fn main() -> std::io::Result<()> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../parts/meshes");
    std::fs::create_dir_all(&dir)?;
    for (name, _) in suregrasp_mesh::shapes::examples() {
        let bytes = suregrasp_mesh::shapes::example_file(name).expect("an example name");
        std::fs::write(dir.join(name), bytes)?;
        println!("wrote parts/meshes/{name}");
    }
    Ok(())
}
