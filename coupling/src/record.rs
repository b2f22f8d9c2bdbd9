//! What a coupled run reports per body after each step (written to bodies/NAME.csv).

use mbd::math::{DQuat, DVec3};
use mbd::Wrench;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyRecord {
    pub time: f64,
    /// Centre of mass (m).
    pub com: DVec3,
    /// Rotation from the reference configuration.
    pub rotation: DQuat,
    /// The hinge angle (rad) for a hinged body, else zero.
    pub angle: f64,
    pub linvel: DVec3,
    pub angvel: DVec3,
    /// Fluid force and torque about the centre of mass (N, N·m; per metre of width in 2-D), from
    /// the corrector (the state at n + ½ that advanced the step).
    pub fluid: Wrench,
    /// What the joint exerts on the body, torque about its anchor; zero for a free body.
    pub reaction_force: DVec3,
    pub reaction_torque: DVec3,
}

impl BodyRecord {
    pub const HEADER: &'static str = "time_s,x_m,y_m,z_m,qw,qx,qy,qz,angle_rad,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,fx_n,fy_n,fz_n,tx_nm,ty_nm,tz_nm,rx_n,ry_n,rz_n,rtx_nm,rty_nm,rtz_nm";

    pub fn csv_row(&self) -> String {
        let v = |d: DVec3| format!("{:.9e},{:.9e},{:.9e}", d.x, d.y, d.z);
        let q = self.rotation;
        format!(
            "{:.9},{},{:.12},{:.12},{:.12},{:.12},{:.9e},{},{},{},{},{},{}",
            self.time,
            v(self.com),
            q.w,
            q.x,
            q.y,
            q.z,
            self.angle,
            v(self.linvel),
            v(self.angvel),
            v(self.fluid.force),
            v(self.fluid.torque),
            v(self.reaction_force),
            v(self.reaction_torque),
        )
    }
}

/// The header of a body's band file: time, then F_x, F_y, F_z of each band, named by its
/// edges (`fx_n@lo:hi`, m).
pub fn bands_header(edges: &[f64]) -> String {
    let mut h = String::from("time_s");
    for w in edges.windows(2) {
        for c in ["fx", "fy", "fz"] {
            h.push_str(&format!(",{c}_n@{:.9}:{:.9}", w[0], w[1]));
        }
    }
    h
}

/// One row of a body's band file.
pub fn bands_row(time: f64, forces: &[DVec3]) -> String {
    let mut r = format!("{time:.9}");
    for f in forces {
        r.push_str(&format!(",{:.9e},{:.9e},{:.9e}", f.x, f.y, f.z));
    }
    r
}
