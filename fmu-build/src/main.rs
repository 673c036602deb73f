//! Builds `target/fmu/efhc.fmu` and `target/fmu/vessel.fmu`: compiles each cdylib in release mode, writes
//! `modelDescription.xml`, the OSP interface file and the documentation from the variable table, and zips the
//! FMU.
//!
//! Usage: `cargo run --release -p fmu-build [-- --model efhc|vessel|all] [--rig path/to/rig.json]
//! [--hull path/to/hydrodynamics.json] [--out DIR] [--write-checked-in]`
//!
//! `--model` chooses the FMU (default `all`: both). `--rig` applies to the EFHC FMU, `--hull` to the vessel
//! FMU. `--write-checked-in` also rewrites `modelDescription/` (EFHC) and `modelDescription/vessel/` (the
//! generated files for the defaults that are kept in the repository and compared by tests).

use efhc::fmi2::logger::Logger;
use efhc::fmi2::xml::describe;
use efhc::fmu::EfhcModel;
use efhc::rig::Rig;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use vessel::fmu::VesselModel;

fn fail(msg: &str) -> ! {
    eprintln!("fmu-build: {msg}");
    std::process::exit(1);
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().expect("workspace root").to_path_buf();
    let mut rig_path: Option<PathBuf> = None;
    let mut out_dir = root.join("target").join("fmu");
    let mut write_checked_in = false;
    let mut model = "all".to_string();
    let mut hull_path: Option<PathBuf> = None;
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--help" | "-h" => {
                println!("{USAGE}");
                return;
            }
            "--model" => {
                i += 1;
                model = args.get(i).unwrap_or_else(|| fail("--model needs efhc, vessel or all")).clone();
                if !["efhc", "vessel", "all"].contains(&model.as_str()) {
                    fail(&format!("--model {model}: expected efhc, vessel or all"));
                }
            }
            "--hull" => {
                i += 1;
                hull_path = Some(PathBuf::from(args.get(i).unwrap_or_else(|| fail("--hull needs a path"))));
            }
            "--rig" => {
                i += 1;
                rig_path = Some(PathBuf::from(args.get(i).unwrap_or_else(|| fail("--rig needs a path"))));
            }
            "--out" => {
                i += 1;
                out_dir = PathBuf::from(args.get(i).unwrap_or_else(|| fail("--out needs a directory")));
            }
            "--write-checked-in" => write_checked_in = true,
            other => fail(&format!("unknown argument `{other}`")),
        }
        i += 1;
    }
    if model == "efhc" || model == "all" {
        build_efhc(&root, &out_dir, rig_path.as_deref(), write_checked_in);
    }
    if model == "vessel" || model == "all" {
        build_vessel(&root, &out_dir, hull_path.as_deref(), write_checked_in);
    }
}

const USAGE: &str = "fmu-build: builds the workspace's FMUs into target/fmu/

usage: cargo run --release -p fmu-build -- [options]
  --model efhc|vessel|all   which FMU to build (default all)
  --rig PATH                EFHC rig description (default: the built-in stage-3 rig)
  --hull PATH               vessel hull data, hydrodynamics.json (default: data/hull/hydrodynamics.json)
  --out DIR                 output directory (default target/fmu)
  --write-checked-in        also rewrite modelDescription/ (EFHC) and modelDescription/vessel/
  --help                    this text

outputs: efhc.fmu, efhc_OspModelDescription.xml, variables.md (EFHC);
         vessel.fmu, vessel_OspModelDescription.xml, vessel_variables.md (vessel)";

fn build_efhc(root: &Path, out_dir: &Path, rig_path: Option<&Path>, write_checked_in: bool) {
    let rig_json = match &rig_path {
        Some(p) => std::fs::read_to_string(p).unwrap_or_else(|e| fail(&format!("cannot read {}: {e}", p.display()))),
        None => efhc::rig::DEFAULT_RIG_JSON.to_string(),
    };
    let rig = Rig::from_json(&rig_json).unwrap_or_else(|e| fail(&format!("rig refused: {e}")));

    // 1. the shared library
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "--lib", "-p", "efhc"])
        .current_dir(root)
        .status()
        .unwrap_or_else(|e| fail(&format!("cannot run cargo: {e}")));
    if !status.success() {
        fail("cargo build of the efhc library failed");
    }
    let so = root.join("target").join("release").join("libefhc.so");
    let so_bytes = std::fs::read(&so).unwrap_or_else(|e| fail(&format!("cannot read {}: {e}", so.display())));

    // 2. generated files, from a resources directory holding the rig
    let staging = out_dir.join("staging");
    let res_dir = staging.join("resources");
    std::fs::create_dir_all(&res_dir).unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", res_dir.display())));
    let rig_text = rig.to_json();
    std::fs::write(res_dir.join("rig.json"), &rig_text).unwrap_or_else(|e| fail(&format!("cannot write rig: {e}")));
    let files = describe::<EfhcModel>(Some(&res_dir), &mut Logger::null("fmu-build")).unwrap_or_else(|e| fail(&e));
    let (osp_name, osp_xml) = files.osp.clone().unwrap_or_else(|| fail("the model has no OSP groups"));

    // 3. the FMU archive
    std::fs::create_dir_all(out_dir).unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", out_dir.display())));
    let fmu_path = out_dir.join("efhc.fmu");
    let entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), files.model_description.clone().into_bytes()),
        ("binaries/linux64/efhc.so".into(), so_bytes),
        ("resources/rig.json".into(), rig_text.into_bytes()),
        ("documentation/index.html".into(), files.html.clone().into_bytes()),
        (format!("extra/{osp_name}"), osp_xml.clone().into_bytes()),
    ];
    write_zip(&fmu_path, &entries);
    std::fs::write(out_dir.join(&osp_name), &osp_xml).unwrap_or_else(|e| fail(&format!("cannot write OSP file: {e}")));
    std::fs::write(out_dir.join("variables.md"), &files.markdown)
        .unwrap_or_else(|e| fail(&format!("cannot write table: {e}")));

    if write_checked_in {
        let md = root.join("modelDescription");
        std::fs::create_dir_all(&md).unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", md.display())));
        std::fs::write(md.join("modelDescription.xml"), &files.model_description)
            .unwrap_or_else(|e| fail(&e.to_string()));
        std::fs::write(md.join(&osp_name), &osp_xml).unwrap_or_else(|e| fail(&e.to_string()));
        std::fs::write(md.join("variables.md"), &files.markdown).unwrap_or_else(|e| fail(&e.to_string()));
        println!("rewrote {}", md.display());
    }

    println!("FMU written: {}", fmu_path.display());
    for (name, bytes) in &entries {
        println!("  {name:<40} {:>10} bytes", bytes.len());
    }
    println!("OSP interface file beside it: {}", out_dir.join(&osp_name).display());
}

fn build_vessel(root: &Path, out_dir: &Path, hull_path: Option<&Path>, write_checked_in: bool) {
    let hull_json = match hull_path {
        Some(p) => std::fs::read_to_string(p).unwrap_or_else(|e| fail(&format!("cannot read {}: {e}", p.display()))),
        None => vessel::hydro::DEFAULT_HULL_JSON.to_string(),
    };
    vessel::hydro::Hull::from_json(&hull_json).unwrap_or_else(|e| fail(&format!("hull data refused: {e}")));

    // 1. the shared library, built alone so that `efhc` comes without its own exports
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "--lib", "-p", "vessel-fmu", "--features", "vessel-exports"])
        .current_dir(root)
        .status()
        .unwrap_or_else(|e| fail(&format!("cannot run cargo: {e}")));
    if !status.success() {
        fail("cargo build of the vessel library failed");
    }
    let so = root.join("target").join("release").join("libvessel.so");
    let so_bytes = std::fs::read(&so).unwrap_or_else(|e| fail(&format!("cannot read {}: {e}", so.display())));

    // 2. generated files, from a resources directory holding the hull data
    let staging = out_dir.join("staging-vessel");
    let res_dir = staging.join("resources");
    std::fs::create_dir_all(&res_dir).unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", res_dir.display())));
    std::fs::write(res_dir.join("hydrodynamics.json"), &hull_json)
        .unwrap_or_else(|e| fail(&format!("cannot write hull data: {e}")));
    let files = describe::<VesselModel>(Some(&res_dir), &mut Logger::null("fmu-build")).unwrap_or_else(|e| fail(&e));
    let (osp_name, osp_xml) = files.osp.clone().unwrap_or_else(|| fail("the vessel model has no OSP groups"));

    // 3. the FMU archive
    std::fs::create_dir_all(out_dir).unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", out_dir.display())));
    let fmu_path = out_dir.join("vessel.fmu");
    let entries: Vec<(String, Vec<u8>)> = vec![
        ("modelDescription.xml".into(), files.model_description.clone().into_bytes()),
        ("binaries/linux64/vessel.so".into(), so_bytes),
        ("resources/hydrodynamics.json".into(), hull_json.into_bytes()),
        ("documentation/index.html".into(), files.html.clone().into_bytes()),
        (format!("extra/{osp_name}"), osp_xml.clone().into_bytes()),
    ];
    write_zip(&fmu_path, &entries);
    std::fs::write(out_dir.join(&osp_name), &osp_xml).unwrap_or_else(|e| fail(&format!("cannot write OSP file: {e}")));
    std::fs::write(out_dir.join("vessel_variables.md"), &files.markdown)
        .unwrap_or_else(|e| fail(&format!("cannot write table: {e}")));

    if write_checked_in {
        let md = root.join("modelDescription").join("vessel");
        std::fs::create_dir_all(&md).unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", md.display())));
        std::fs::write(md.join("modelDescription.xml"), &files.model_description)
            .unwrap_or_else(|e| fail(&e.to_string()));
        std::fs::write(md.join(&osp_name), &osp_xml).unwrap_or_else(|e| fail(&e.to_string()));
        std::fs::write(md.join("variables.md"), &files.markdown).unwrap_or_else(|e| fail(&e.to_string()));
        println!("rewrote {}", md.display());
    }

    println!("FMU written: {}", fmu_path.display());
    for (name, bytes) in &entries {
        println!("  {name:<40} {:>10} bytes", bytes.len());
    }
    println!("OSP interface file beside it: {}", out_dir.join(&osp_name).display());
}

fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) {
    let file = std::fs::File::create(path).unwrap_or_else(|e| fail(&format!("cannot create {}: {e}", path.display())));
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), opts).unwrap_or_else(|e| fail(&format!("zip: {e}")));
        zip.write_all(bytes).unwrap_or_else(|e| fail(&format!("zip: {e}")));
    }
    zip.finish().unwrap_or_else(|e| fail(&format!("zip: {e}")));
}
