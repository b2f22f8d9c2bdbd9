//! VTK XML PolyData (.vtp) particle files with raw appended binary data, and the .pvd series
//! that lets ParaView play them in time.

use std::io::Write;
use std::path::Path;

/// One output frame, copied out of the state so the writer thread owns it.
pub struct Frame {
    pub time: f64,
    pub pos: Vec<[f32; 3]>,
    pub vel: Vec<[f32; 3]>,
    pub rho: Vec<f32>,
    pub press: Vec<f32>,
    pub kind: Vec<u8>,
    pub id: Vec<u32>,
}

impl Frame {
    pub fn capture(model: &sph_core::Model, state: &sph_core::State) -> Self {
        let p = &state.particles;
        Frame {
            time: state.time,
            pos: p
                .pos
                .iter()
                .map(|x| [x[0] as f32, x[1] as f32, x[2] as f32])
                .collect(),
            vel: p.vel.clone(),
            rho: p.rho.clone(),
            press: p.rho.iter().map(|&r| model.eos.pressure_f32(r)).collect(),
            kind: p.kind.iter().map(|&k| k as u8).collect(),
            id: p.id.clone(),
        }
    }
}

/// Little-endian bytes of plain numbers, as the appended raw data wants them.
trait LeBytes {
    fn put_le(&self, out: &mut Vec<u8>);
}
impl LeBytes for f32 {
    fn put_le(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}
impl LeBytes for u32 {
    fn put_le(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}
impl LeBytes for i32 {
    fn put_le(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.to_le_bytes());
    }
}
impl LeBytes for [f32; 3] {
    fn put_le(&self, out: &mut Vec<u8>) {
        self.iter().for_each(|v| v.put_le(out));
    }
}

fn bytes<T: LeBytes>(v: &[T]) -> Vec<u8> {
    let mut out = Vec::new();
    v.iter().for_each(|x| x.put_le(&mut out));
    out
}

pub fn write_vtp(path: &Path, f: &Frame) -> std::io::Result<()> {
    let n = f.pos.len();
    let conn: Vec<i32> = (0..n as i32).collect();
    let offs: Vec<i32> = (1..=n as i32).collect();
    let arrays: Vec<(&str, &str, usize, Vec<u8>)> = vec![
        ("Points", "Float32", 3, bytes(&f.pos)),
        ("velocity", "Float32", 3, bytes(&f.vel)),
        ("density", "Float32", 1, bytes(&f.rho)),
        ("pressure", "Float32", 1, bytes(&f.press)),
        ("kind", "UInt8", 1, f.kind.clone()),
        ("id", "UInt32", 1, bytes(&f.id)),
        ("connectivity", "Int32", 1, bytes(&conn)),
        ("offsets", "Int32", 1, bytes(&offs)),
    ];
    let mut offset = 0usize;
    let mut tags = vec![];
    for (name, ty, comps, data) in &arrays {
        tags.push(format!(
            "<DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"{comps}\" format=\"appended\" offset=\"{offset}\"/>"
        ));
        offset += 8 + data.len();
    }
    let mut w = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(w, "<?xml version=\"1.0\"?>")?;
    writeln!(w, "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">")?;
    writeln!(
        w,
        "<PolyData><Piece NumberOfPoints=\"{n}\" NumberOfVerts=\"{n}\">"
    )?;
    writeln!(w, "<Points>{}</Points>", tags[0])?;
    writeln!(
        w,
        "<PointData Scalars=\"density\" Vectors=\"velocity\">{}{}{}{}{}</PointData>",
        tags[1], tags[2], tags[3], tags[4], tags[5]
    )?;
    writeln!(w, "<Verts>{}{}</Verts>", tags[6], tags[7])?;
    writeln!(w, "</Piece></PolyData>")?;
    write!(w, "<AppendedData encoding=\"raw\">_")?;
    for (_, _, _, data) in &arrays {
        w.write_all(&(data.len() as u64).to_le_bytes())?;
        w.write_all(data)?;
    }
    writeln!(w, "</AppendedData>")?;
    writeln!(w, "</VTKFile>")?;
    w.flush()
}

pub fn write_pvd(path: &Path, frames: &[(f64, String)]) -> std::io::Result<()> {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n",
    );
    for (t, file) in frames {
        s += &format!("<DataSet timestep=\"{t}\" group=\"\" part=\"0\" file=\"{file}\"/>\n");
    }
    s += "</Collection>\n</VTKFile>\n";
    std::fs::write(path, s)
}

/// Reads back the (time, file) entries of a .pvd written by `write_pvd`.
pub fn read_pvd(path: &Path) -> Vec<(f64, String)> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return vec![];
    };
    let attr = |line: &str, key: &str| -> Option<String> {
        let i = line.find(&format!("{key}=\""))? + key.len() + 2;
        let j = line[i..].find('"')? + i;
        Some(line[i..j].to_string())
    };
    text.lines()
        .filter_map(|l| Some((attr(l, "timestep")?.parse().ok()?, attr(l, "file")?)))
        .collect()
}
