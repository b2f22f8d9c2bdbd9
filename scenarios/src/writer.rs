//! The output writer thread: the step loop sends frames, gauge rows and checkpoints through a
//! bounded crossbeam channel and never waits on the disk (unless the writer falls a few frames
//! behind, which bounds memory).

use crate::vtk::{self, Frame};
use crossbeam_channel::{bounded, Sender};
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::thread::JoinHandle;

pub enum Msg {
    Gauges {
        time: f64,
        rows: Vec<Vec<f64>>,
    },
    Vtk {
        index: u64,
        frame: Frame,
    },
    Checkpoint {
        index: u64,
        bytes: Vec<u8>,
    },
    /// One CSV row per body file, in the order of the files given to `start`.
    Bodies {
        rows: Vec<String>,
    },
}

pub struct Writer {
    tx: Option<Sender<Msg>>,
    handle: Option<JoinHandle<std::io::Result<()>>>,
}

/// Where a resumed run takes its files up: the checkpoint's time and the gauge samples taken
/// by then (0 in checkpoints from before the count: the rows are then kept by time).
#[derive(Clone, Copy, Debug)]
pub struct ResumeAt {
    pub time: f64,
    pub samples: u64,
}

/// Keeps the header and the rows of a CSV that the checkpoint had seen: the first `samples`
/// whole rows. Counting, not comparing times, because a row's time is printed rounded and may
/// read later than the checkpoint it preceded; a row cut short by a crash is never kept.
fn truncate_csv(path: &Path, at: ResumeAt) -> std::io::Result<()> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return Ok(());
    };
    let whole = text.split_inclusive('\n').filter(|l| l.ends_with('\n'));
    let kept: String = if at.samples > 0 {
        whole.take(1 + at.samples as usize).collect()
    } else {
        let t = at.time;
        whole
            .filter(|l| {
                l.split(',')
                    .next()
                    .and_then(|v| v.parse::<f64>().ok())
                    .is_none_or(|v| v <= t)
            })
            .collect()
    };
    std::fs::write(path, kept)
}

/// A record file and where it is, to name it in errors.
type Csv = (PathBuf, BufWriter<File>);

/// An I/O error with the path it happened at.
fn named(e: std::io::Error, path: &Path) -> std::io::Error {
    std::io::Error::new(e.kind(), format!("{}: {e}", path.display()))
}

/// What the writer thread holds: the open record files and the VTK series.
struct Files {
    dir: PathBuf,
    gauges: Vec<Csv>,
    bodies: Vec<Csv>,
    pvd: PathBuf,
    frames: Vec<(f64, String)>,
}

impl Files {
    fn take(&mut self, msg: Msg) -> std::io::Result<()> {
        match msg {
            Msg::Gauges { time, rows } => {
                for ((path, f), row) in self.gauges.iter_mut().zip(rows) {
                    let line = (|| {
                        write!(f, "{time:.6}")?;
                        for v in row {
                            write!(f, ",{v:.6e}")?;
                        }
                        writeln!(f)
                    })();
                    line.map_err(|e| named(e, path))?;
                }
            }
            Msg::Bodies { rows } => {
                for ((path, f), row) in self.bodies.iter_mut().zip(rows) {
                    writeln!(f, "{row}").map_err(|e| named(e, path))?;
                }
            }
            Msg::Vtk { index, frame } => {
                let name = format!("particles_{index:05}.vtp");
                let path = self.dir.join("vtk").join(&name);
                vtk::write_vtp(&path, &frame).map_err(|e| named(e, &path))?;
                self.frames.push((frame.time, name));
                vtk::write_pvd(&self.pvd, &self.frames).map_err(|e| named(e, &self.pvd))?;
            }
            Msg::Checkpoint { index, bytes } => {
                // The rows sent before this checkpoint go to disk before it exists: a run
                // killed later resumes from it with its records whole.
                self.flush()?;
                let cdir = self.dir.join("checkpoints");
                write_synced(&cdir, &crate::checkpoint::file_name(index), &bytes)?;
                if index >= 2 {
                    let old = cdir.join(crate::checkpoint::file_name(index - 2));
                    let _ = std::fs::remove_file(old);
                }
            }
        }
        Ok(())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        for (path, f) in self.gauges.iter_mut().chain(self.bodies.iter_mut()) {
            f.flush().map_err(|e| named(e, path))?;
        }
        Ok(())
    }
}

/// Writes `bytes` to `dir/name` whole or not at all: to a temporary file, synced to the disk,
/// then renamed over the name (and the directory synced), so a crash or a full disk never
/// leaves a half file under that name.
fn write_synced(dir: &Path, name: &str, bytes: &[u8]) -> std::io::Result<()> {
    let tmp = dir.join("partial.tmp");
    let named = |e: std::io::Error, p: &Path| {
        std::io::Error::new(e.kind(), format!("{}: {e}", p.display()))
    };
    let written = File::create(&tmp).and_then(|mut f| {
        f.write_all(bytes)?;
        f.sync_all()
    });
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(named(e, &dir.join(name)));
    }
    std::fs::rename(&tmp, dir.join(name)).map_err(|e| named(e, &dir.join(name)))?;
    // The rename itself reaches the disk with the directory.
    File::open(dir)
        .and_then(|d| d.sync_all())
        .map_err(|e| named(e, dir))
}

impl Writer {
    /// Opens the gauge files and the body files (`bodies`: file stem and header) (`resume_at`: keep existing rows up to that time) and starts the thread.
    pub fn start(
        dir: &Path,
        gauges: &[(String, &'static str)],
        bodies: &[(String, String)],
        resume_at: Option<ResumeAt>,
    ) -> std::io::Result<Self> {
        for sub in ["gauges", "vtk", "checkpoints"] {
            std::fs::create_dir_all(dir.join(sub))?;
        }
        if !bodies.is_empty() {
            std::fs::create_dir_all(dir.join("bodies"))?;
        }
        let open = |path: PathBuf, header: &str| -> std::io::Result<Csv> {
            // A resumed run keeps a file it has; one it lacks (a new output) gets its header.
            let f = if let (Some(at), true) = (resume_at, path.is_file()) {
                truncate_csv(&path, at).map_err(|e| named(e, &path))?;
                OpenOptions::new().append(true).create(true).open(&path)
            } else {
                File::create(&path).and_then(|mut f| writeln!(f, "{header}").map(|_| f))
            };
            let f = f.map_err(|e| named(e, &path))?;
            Ok((path, BufWriter::new(f)))
        };
        let mut gauge_files = vec![];
        for (name, header) in gauges {
            let path = dir.join("gauges").join(format!("{name}.csv"));
            gauge_files.push(open(path, header)?);
        }
        let mut body_files = vec![];
        for (stem, header) in bodies {
            let path = dir.join("bodies").join(format!("{stem}.csv"));
            body_files.push(open(path, header)?);
        }
        let pvd = dir.join("vtk").join("particles.pvd");
        let frames = match resume_at {
            Some(at) => vtk::read_pvd(&pvd)
                .into_iter()
                .filter(|f| f.0 <= at.time)
                .collect(),
            None => vec![],
        };
        let mut files = Files {
            dir: dir.to_path_buf(),
            gauges: gauge_files,
            bodies: body_files,
            pvd,
            frames,
        };
        let (tx, rx) = bounded::<Msg>(4);
        let handle = std::thread::spawn(move || -> std::io::Result<()> {
            for msg in rx {
                files.take(msg)?;
            }
            files.flush()
        });
        Ok(Writer {
            tx: Some(tx),
            handle: Some(handle),
        })
    }

    /// Hands a message to the writer thread; false when the thread has stopped on an error
    /// (which [`Writer::finish`] returns).
    pub fn send(&self, msg: Msg) -> bool {
        self.tx.as_ref().expect("writer open").send(msg).is_ok()
    }

    /// Closes the channel and waits until everything is on disk.
    pub fn finish(mut self) -> std::io::Result<()> {
        drop(self.tx.take());
        match self.handle.take().map(|h| h.join()) {
            Some(Ok(r)) => r,
            Some(Err(_)) => Err(std::io::Error::other("output writer thread panicked")),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Once a checkpoint is on disk, so is every gauge and body row sent before it, although
    /// the writer is still open (a run killed then would otherwise resume with a gap).
    #[test]
    fn rows_before_a_checkpoint_are_on_disk_when_it_appears() {
        let dir = std::env::temp_dir().join(format!("spindrift-writer-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let bodies = [("box".to_string(), "time_s,fx_n".to_string())];
        let w = Writer::start(&dir, &[("g".to_string(), "time_s,v")], &bodies, None).unwrap();
        for i in 0..5 {
            let t = 0.1 * i as f64;
            w.send(Msg::Gauges {
                time: t,
                rows: vec![vec![t]],
            });
            w.send(Msg::Bodies {
                rows: vec![format!("{t},1")],
            });
        }
        w.send(Msg::Checkpoint {
            index: 0,
            bytes: vec![1, 2, 3],
        });
        let ckpt = dir
            .join("checkpoints")
            .join(crate::checkpoint::file_name(0));
        let start = std::time::Instant::now();
        while !ckpt.is_file() {
            assert!(start.elapsed().as_secs() < 20, "no checkpoint written");
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        let lines = |p: PathBuf| std::fs::read_to_string(p).unwrap().lines().count();
        assert_eq!(lines(dir.join("gauges").join("g.csv")), 6);
        assert_eq!(lines(dir.join("bodies").join("box.csv")), 6);
        w.finish().unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
