//! The String parameter `terrain.file` through the C ABI: fmi2SetString names a height map
//! (relative to the resources directory, or absolute), fmi2GetString gives the name back, the
//! run is the library's own on the same map bit for bit, a bad file is refused at the call
//! naming the file and the line, and an FMU state carries the map: a round trip continues bit
//! for bit, and a state whose map file changed since is refused naming the file.

use crate::host::*;
use fmi_sys::fmi2::*;
use std::ffi::{CStr, CString};
use std::path::Path;
use std::ptr::null_mut;
use triwheel::Params;
use triwheel::fmu::variables::Base;
use triwheel::params::TerrainKind;

/// A gentle two-way undulation, 1 cm spacing over +-0.6 m: every foot on a curved surface.
fn undulation() -> String {
    let mut s = String::from("# x0, y0, spacing\n-0.6, -0.6, 0.01\n");
    for j in 0..121 {
        let y = -0.6 + 0.01 * j as f64;
        let row: Vec<String> = (0..121)
            .map(|i| {
                let x = -0.6 + 0.01 * i as f64;
                format!("{:?}", 0.004 * (6.0 * x).sin() * (4.0 * y).cos())
            })
            .collect();
        s += &row.join(",");
        s.push('\n');
    }
    s
}

impl Inst<'_> {
    pub(crate) fn set_string(&self, name: &str, v: &str) -> fmi2Status {
        let vr = vr_of(name, Base::String);
        let c = CString::new(v).unwrap();
        let p = c.as_ptr();
        unsafe { self.b.fmi2SetString(self.c, &vr, 1, &p) }
    }
    pub(crate) fn get_string(&self, name: &str) -> String {
        let vr = vr_of(name, Base::String);
        let mut p = std::ptr::null();
        assert_eq!(unsafe { self.b.fmi2GetString(self.c, &vr, 1, &mut p) }, OK, "{:?}", messages(&self.name));
        unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()
    }
}

fn on_map(inst: &Inst, file: &str) {
    assert_eq!(inst.set_string("terrain.file", file), OK, "{:?}", messages(&inst.name));
    assert_eq!(inst.set_int("terrain.kind", TerrainKind::HeightMap as i32), OK);
}

#[test]
fn a_height_map_set_by_name_runs_as_the_librarys_and_its_state_round_trips() {
    let (b, dir) = load("hmap");
    std::fs::write(dir.join("resources/ground.csv"), undulation()).unwrap();
    let inst = Inst::new(&b, &dir, "hmap");
    on_map(&inst, "ground.csv");
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.get_string("terrain.file"), "ground.csv");
    assert_eq!(inst.exit(), OK, "{:?}", messages("hmap"));
    let dt = 1e-3;
    let fmu = inst.run(0.0, dt, 400);
    let mut p = Params::default();
    p.terrain.kind = TerrainKind::HeightMap;
    p.use_height_map(&dir.join("resources/ground.csv")).unwrap();
    assert_bitwise(&fmu, &direct_run(&p, dt, 400));
    // A fixed parameter: refused once initialised, naming it.
    assert_eq!(inst.set_string("terrain.file", "ground.csv"), ERROR);
    assert!(logged("hmap", "terrain.file is a fixed parameter"));

    // The state, in memory and serialized into a fresh instance (which never set the file).
    let t1 = inst.get_real("time");
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
    let next = inst.run(t1, dt, 200);
    let bytes = inst.serialize(s);
    let fresh = Inst::new(&b, &dir, "hmap-fresh");
    let mut s2 = fresh.restore(&bytes);
    assert_eq!(fresh.get_string("terrain.file"), "ground.csv");
    assert_bitwise(&fresh.run(t1, dt, 200), &next);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(fresh.c, &mut s2) }, OK);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK);

    // The file edited since: the state is refused, naming the file.
    let mut edited = undulation();
    let last = edited.lines().last().unwrap().to_string();
    edited.push_str(&last);
    edited.push('\n');
    std::fs::write(dir.join("resources/ground.csv"), edited).unwrap();
    let other = Inst::new(&b, &dir, "hmap-edited");
    assert_eq!(other.try_restore(&bytes.iter().map(|&x| x as u8).collect::<Vec<_>>()), ERROR);
    assert!(logged("hmap-edited", "terrain.file \"ground.csv\""), "{:?}", messages("hmap-edited"));
    assert!(logged("hmap-edited", "now holds another map"), "{:?}", messages("hmap-edited"));
    drop(other);

    // fmi2Reset forgets the map.
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
    assert_eq!(inst.setup(None), OK);
    assert_eq!(inst.enter(), OK);
    assert_eq!(inst.get_string("terrain.file"), "");
}

#[test]
fn a_bad_height_map_is_refused_at_fmi2_set_string_naming_file_and_line() {
    let (b, dir) = load("hmap-bad");
    let res = dir.join("resources");
    std::fs::write(res.join("ragged.csv"), "0, 0, 0.1\n0, 0, 0\n0, 0\n").unwrap();
    let inst = Inst::new(&b, &dir, "hmap-bad");
    assert_eq!(inst.set_string("terrain.file", "ragged.csv"), ERROR);
    let want = format!("{}, line 3: 2 heights where the rows above have 3", res.join("ragged.csv").display());
    assert!(logged("hmap-bad", &want), "{:?}", messages("hmap-bad"));
    assert_eq!(inst.set_string("terrain.file", "missing.csv"), ERROR);
    assert!(logged("hmap-bad", "missing.csv"), "{:?}", messages("hmap-bad"));
    // An absolute name works as well.
    let abs = std::env::temp_dir().join(format!("triwheel-hmap-abs-{}.csv", std::process::id()));
    std::fs::write(&abs, "0, 0, 0.5\n0, 0\n0, 0\n").unwrap();
    on_map(&inst, abs.to_str().unwrap());
    inst.init();
    assert_eq!(inst.get_string("terrain.file"), abs.to_str().unwrap());
    assert_eq!(inst.step(0.0, 1e-3), OK);
    // height_map without a file is refused at initialisation, naming the parameters.
    let none = Inst::new(&b, &dir, "hmap-none");
    assert_eq!(none.set_int("terrain.kind", TerrainKind::HeightMap as i32), OK);
    assert_eq!(none.setup(None), OK);
    assert_eq!(none.enter(), OK);
    assert_eq!(none.exit(), ERROR);
    assert!(logged("hmap-none", "terrain.file"), "{:?}", messages("hmap-none"));
    let _ = std::fs::remove_file(Path::new(&abs));
}
