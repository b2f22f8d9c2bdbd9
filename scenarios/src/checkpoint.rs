//! Checkpoints: a `State` plus the output counters, in a small self-describing binary file
//! (a JSON header, then the raw little-endian particle arrays), so a restart is bit-exact. The
//! file ends with a CRC-32 of everything before it: a damaged file (a flipped byte anywhere, a
//! truncation) is refused, and a resume falls back to the older checkpoint kept beside it.

use coupling::CouplerState;
use serde::{Deserialize, Serialize};
use sph_core::{Kind, OpenState, Particles, State};
use std::path::{Path, PathBuf};

/// Format 2 ends with the checksum; format 1 (no checksum) is still read.
const MAGIC: &[u8; 8] = b"SPDRCKP2";
const MAGIC_V1: &[u8; 8] = b"SPDRCKP1";

/// Where the output schedule stood when the checkpoint was taken.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counters {
    pub next_gauge: u64,
    pub next_vtk: u64,
    pub next_checkpoint: u64,
    /// Wall time (ms) the run had taken, over all its segments, when this was written: a
    /// resumed run's summary reports the whole run's cost, not only its last segment's.
    /// Absent (0) in checkpoints written before it.
    #[serde(default)]
    pub wall_ms: u64,
    /// Gauge samples taken (rows in each gauge and body file); absent (0) in checkpoints
    /// written before it.
    #[serde(default)]
    pub samples: u64,
}

#[derive(Serialize, Deserialize)]
struct Header {
    time: f64,
    step: u64,
    dt_next: f64,
    removed_out_of_domain: u64,
    first_removal_time: Option<f64>,
    n: usize,
    counters: Counters,
    /// The body graph and coupling state of a scene with bodies.
    #[serde(default)]
    bodies: Option<CouplerState>,
    /// Open-boundary phases and balance; absent in checkpoints written before them.
    #[serde(default)]
    open: OpenState,
}

/// What a checkpoint holds: everything a resumed run needs to continue bit for bit.
#[derive(Clone, Debug)]
pub struct Saved {
    pub state: State,
    pub counters: Counters,
    pub bodies: Option<CouplerState>,
    /// What resuming from it had to say (an older checkpoint used because the newest was
    /// damaged), for the log and `summary.json`.
    pub notes: Vec<String>,
}

pub fn encode(state: &State, counters: Counters, bodies: Option<CouplerState>) -> Vec<u8> {
    let p = &state.particles;
    let header = serde_json::to_vec(&Header {
        time: state.time,
        step: state.step,
        dt_next: state.dt_next,
        removed_out_of_domain: state.removed_out_of_domain,
        first_removal_time: state.first_removal_time,
        n: p.len(),
        counters,
        bodies,
        open: state.open.clone(),
    })
    .expect("header serialises");
    let mut out = Vec::with_capacity(16 + header.len() + p.len() * 45);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&(header.len() as u64).to_le_bytes());
    out.extend_from_slice(&header);
    for x in &p.pos {
        x.iter()
            .for_each(|v| out.extend_from_slice(&v.to_le_bytes()));
    }
    for v in &p.vel {
        v.iter()
            .for_each(|c| out.extend_from_slice(&c.to_le_bytes()));
    }
    p.rho
        .iter()
        .for_each(|r| out.extend_from_slice(&r.to_le_bytes()));
    p.kind.iter().for_each(|k| out.push(*k as u8));
    p.id.iter()
        .for_each(|i| out.extend_from_slice(&i.to_le_bytes()));
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

pub fn decode(bytes: &[u8]) -> Result<Saved, String> {
    let bad = |what: &str| format!("checkpoint is damaged or not a Spindrift checkpoint ({what})");
    if bytes.len() < 16 || (&bytes[..8] != MAGIC && &bytes[..8] != MAGIC_V1) {
        return Err(bad("magic"));
    }
    let bytes = if &bytes[..8] == MAGIC {
        let (data, tail) = bytes.split_at(bytes.len() - 4);
        let stored = u32::from_le_bytes(tail.try_into().unwrap());
        let computed = crc32fast::hash(data);
        if stored != computed {
            return Err(bad(&format!(
                "checksum: stored {stored:08x}, computed {computed:08x}"
            )));
        }
        data
    } else {
        bytes
    };
    let hl = u64::from_le_bytes(bytes[8..16].try_into().unwrap()) as usize;
    let h: Header = serde_json::from_slice(bytes.get(16..16 + hl).ok_or_else(|| bad("header"))?)
        .map_err(|e| bad(&e.to_string()))?;
    let n = h.n;
    let body = &bytes[16 + hl..];
    if body.len() != n * 45 {
        return Err(bad("length"));
    }
    let (pos_b, rest) = body.split_at(n * 24);
    let (vel_b, rest) = rest.split_at(n * 12);
    let (rho_b, rest) = rest.split_at(n * 4);
    let (kind_b, id_b) = rest.split_at(n);
    let f64s = |b: &[u8]| -> Vec<f64> {
        b.chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect()
    };
    let f32s = |b: &[u8]| -> Vec<f32> {
        b.chunks_exact(4)
            .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
            .collect()
    };
    let pos = f64s(pos_b)
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let vel = f32s(vel_b)
        .chunks_exact(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    let kind = kind_b
        .iter()
        .map(|&k| match k {
            0 => Ok(Kind::Fluid),
            1 => Ok(Kind::Wall),
            2 => Ok(Kind::Body),
            3 => Ok(Kind::Buffer),
            _ => Err(bad("particle kind")),
        })
        .collect::<Result<Vec<_>, _>>()?;
    let id = id_b
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes(c.try_into().unwrap()))
        .collect();
    let state = State {
        time: h.time,
        step: h.step,
        dt_next: h.dt_next,
        particles: Particles {
            pos,
            vel,
            rho: f32s(rho_b),
            kind,
            id,
        },
        removed_out_of_domain: h.removed_out_of_domain,
        first_removal_time: h.first_removal_time,
        open: h.open,
    };
    Ok(Saved {
        state,
        counters: h.counters,
        bodies: h.bodies,
        notes: vec![],
    })
}

pub fn file_name(index: u64) -> String {
    format!("ckpt_{index:05}.bin")
}

/// The newest checkpoint in a run directory (by index), if any.
pub fn latest(run_dir: &Path) -> Option<PathBuf> {
    newest_first(run_dir).into_iter().next()
}

/// The checkpoints of a run directory, newest (highest index) first.
pub fn newest_first(run_dir: &Path) -> Vec<PathBuf> {
    let Ok(dir) = std::fs::read_dir(run_dir.join("checkpoints")) else {
        return vec![];
    };
    let mut found: Vec<(u64, PathBuf)> = dir
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().to_string();
            let i = name
                .strip_prefix("ckpt_")
                .and_then(|s| s.strip_suffix(".bin"))
                .and_then(|s| s.parse().ok())?;
            Some((i, e.path()))
        })
        .collect();
    found.sort_by_key(|f| std::cmp::Reverse(f.0));
    found.into_iter().map(|f| f.1).collect()
}

/// The newest checkpoint of a run directory that reads back whole; each damaged newer one is
/// named in the result's notes. Errors when none is good, naming each and why.
pub fn newest_good(run_dir: &Path) -> Result<(PathBuf, Saved), String> {
    let all = newest_first(run_dir);
    if all.is_empty() {
        let dir = run_dir.join("checkpoints");
        return Err(format!("resume: no checkpoint in {}", dir.display()));
    }
    let mut damaged = vec![];
    for ck in all {
        let read = std::fs::read(&ck).map_err(|e| e.to_string());
        match read.and_then(|b| decode(&b)) {
            Ok(mut saved) => {
                saved.notes = damaged
                    .iter()
                    .map(|d| format!("{d}; resumed from the older {}", ck.display()))
                    .collect();
                return Ok((ck, saved));
            }
            Err(e) => damaged.push(format!("{}: {e}", ck.display())),
        }
    }
    Err(format!(
        "resume: no good checkpoint: {}",
        damaged.join("; ")
    ))
}

/// A run directory made ready to continue: its scene built again and its newest checkpoint.
pub fn resume(run_dir: &Path) -> Result<(crate::build::Built, Saved), String> {
    let scene =
        crate::validate::load(&run_dir.join("scene.json")).map_err(|e| format!("resume: {e}"))?;
    let (_, saved) = newest_good(run_dir)?;
    for n in &saved.notes {
        eprintln!("warning: {n}");
    }
    let built = crate::build::build(&scene, None).map_err(|e| e.to_string())?;
    Ok((built, saved))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_is_exact() {
        let mut p = Particles::default();
        p.push(
            [0.1, -2.0, 1e-9],
            [1.5, f32::MIN_POSITIVE, -3.0],
            1001.25,
            Kind::Fluid,
            7,
        );
        p.push([3.0, 0.0, 0.0], [0.0; 3], 1000.0, Kind::Wall, 0);
        let s = State {
            time: 1.25,
            step: 42,
            dt_next: 1e-4,
            particles: p,
            removed_out_of_domain: 3,
            first_removal_time: Some(0.5),
            open: Default::default(),
        };
        let c = Counters {
            next_gauge: 5,
            next_vtk: 2,
            next_checkpoint: 1,
            wall_ms: 12_345,
            samples: 7,
        };
        let back = decode(&encode(&s, c, None)).unwrap();
        assert_eq!(back.state, s);
        assert_eq!(back.counters, c);
        assert!(back.bodies.is_none());
        assert!(decode(b"nonsense").is_err());
    }

    /// The open-boundary state round-trips, and a checkpoint written before it existed (no
    /// `open` in the header) still reads, with an empty one.
    #[test]
    fn open_state_round_trips_and_old_headers_read() {
        let mut p = Particles::default();
        p.push([0.0; 3], [0.1, 0.0, 0.0], 1000.0, Kind::Buffer, 9);
        let mut s = State {
            particles: p,
            ..Default::default()
        };
        s.open.phase = vec![vec![0.25e-2, 0.5e-2]];
        s.open.next_id = 12;
        s.open.balance.created = 3;
        let bytes = encode(&s, Counters::default(), None);
        assert_eq!(decode(&bytes).unwrap().state, s);
        let hl = u64::from_le_bytes(bytes[8..16].try_into().unwrap()) as usize;
        let mut header: serde_json::Value = serde_json::from_slice(&bytes[16..16 + hl]).unwrap();
        header.as_object_mut().unwrap().remove("open");
        let h = serde_json::to_vec(&header).unwrap();
        // Format 1: no checksum at the end.
        let mut old = MAGIC_V1.to_vec();
        old.extend_from_slice(&(h.len() as u64).to_le_bytes());
        old.extend_from_slice(&h);
        old.extend_from_slice(&bytes[16 + hl..bytes.len() - 4]);
        let back = decode(&old).unwrap().state;
        assert_eq!(back.open, OpenState::default());
        assert_eq!(back.particles, s.particles);
    }

    /// A checkpoint of a built-in scene after a few steps, through the simulation.
    fn checkpoint_of(name: &str, dp: f64) -> Vec<u8> {
        let scene = crate::builtin::resolve(name).unwrap();
        let mut b = crate::build::build(&scene, Some(dp)).unwrap();
        let mut sim = crate::simulation::Simulation::of(&mut b).unwrap();
        for _ in 0..3 {
            sim.step().unwrap();
        }
        sim.checkpoint(Counters::default())
    }

    /// One byte flipped anywhere is caught: every byte of the header (with the body graph's
    /// state and the open-boundary books), a spread of bytes over the particle arrays, and the
    /// checksum itself; so is every truncation tried.
    #[test]
    fn a_flipped_byte_anywhere_is_caught() {
        for (name, dp, key) in [
            ("floating-box-2d", 0.02, "\"graph\""),
            ("open-still-3d", 0.04, "\"phase\""),
        ] {
            let bytes = checkpoint_of(name, dp);
            assert!(decode(&bytes).is_ok());
            let hl = u64::from_le_bytes(bytes[8..16].try_into().unwrap()) as usize;
            let header = String::from_utf8_lossy(&bytes[16..16 + hl]).to_string();
            assert!(header.contains(key), "{name}: the header holds {key}");
            let n = bytes.len();
            let spots = (0..16 + hl).chain((16 + hl..n).step_by(53)).chain(n - 4..n);
            let mut tried = 0;
            for i in spots {
                let mut b = bytes.clone();
                b[i] ^= 0x5a;
                let e = decode(&b)
                    .err()
                    .unwrap_or_else(|| panic!("{name}: byte {i} not caught"));
                assert!(e.contains("damaged"), "{e}");
                tried += 1;
            }
            for cut in [n - 1, n - 4, n / 2, 17] {
                assert!(decode(&bytes[..cut]).is_err(), "{name}: cut at {cut}");
            }
            println!("{name}: {tried} flipped bytes of {n} caught");
        }
    }
}
