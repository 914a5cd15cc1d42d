//! The CSV files of `tyre simulate`: time histories, tread snapshots, frequency response.

use std::fmt::Write as _;
use std::io::Write;

use tyre::dynamics::{Sample, Simulation};

use crate::text::{csv_field, csv_number};

/// The CSV header of the time histories: each column with its unit.
pub const HEADER: &str = "time_s,x1_m,x2_m,x3_m,v1_m_s,v2_m_s,v3_m_s,yaw_rad,yaw_rate_rad_s,spin_rad,spin_rate_rad_s,heading_rad,speed_m_s,slip_angle_rad,d2,f1_N,f2_N,p_N,m2_Nm,m3_Nm,ground_fx_N,ground_fy_N,ground_fz_N,ground_m3_Nm,alpha1_rad,alpha2_rad,contact_length_m,stuck_nodes,run";

/// The CSV header of the tread snapshots.
pub const TREAD_HEADER: &str =
    "time_s,node,phi_rad,u,v,w,x_m,y_m,z_m,stuck,reaction_x_N,reaction_y_N,reaction_z_N,run";

/// The CSV header of the frequency response.
pub const RESPONSE_HEADER: &str = "run,frequency_hz,wavelength_m,load_N,slip_amplitude_rad,f2_amplitude_N,f2_mean_N,gain_N_per_rad,cornering_stiffness_N_per_rad,gain_ratio,phase_deg,periods,window_start_s,window_end_s";

/// The numeric columns of the time histories, with their units: the first columns of
/// [`HEADER`], also the keys of the Python package's histories.
pub const HISTORY_COLUMNS: [&str; 27] = [
    "time_s",
    "x1_m",
    "x2_m",
    "x3_m",
    "v1_m_s",
    "v2_m_s",
    "v3_m_s",
    "yaw_rad",
    "yaw_rate_rad_s",
    "spin_rad",
    "spin_rate_rad_s",
    "heading_rad",
    "speed_m_s",
    "slip_angle_rad",
    "d2",
    "f1_N",
    "f2_N",
    "p_N",
    "m2_Nm",
    "m3_Nm",
    "ground_fx_N",
    "ground_fy_N",
    "ground_fz_N",
    "ground_m3_Nm",
    "alpha1_rad",
    "alpha2_rad",
    "contact_length_m",
];

/// One sample as the values of [`HISTORY_COLUMNS`] (the contact edges NaN while the tread is
/// off the ground).
pub fn history_values(s: &Sample) -> [f64; 27] {
    let h = &s.hub;
    let l = &s.loads;
    let (a1, a2, len) = s.edges.map_or((f64::NAN, f64::NAN, f64::NAN), |e| {
        (e.alpha1, e.alpha2, e.contact_length)
    });
    [
        s.time,
        h.position[0],
        h.position[1],
        h.position[2],
        h.velocity[0],
        h.velocity[1],
        h.velocity[2],
        h.yaw,
        h.yaw_rate,
        h.spin,
        h.spin_rate,
        s.heading,
        s.speed,
        s.slip_angle,
        s.d2,
        l.f1,
        l.f2,
        l.p,
        l.m2,
        l.m3,
        s.ground_force[0],
        s.ground_force[1],
        s.ground_force[2],
        s.ground_m3,
        a1,
        a2,
        len,
    ]
}

/// Writes the time histories of every run of `sim` (header [`HEADER`]).
pub fn histories(w: &mut dyn Write, sim: &Simulation) -> std::io::Result<()> {
    writeln!(w, "{HEADER}")?;
    let mut line = String::with_capacity(512);
    for run in &sim.runs {
        let label = csv_field(&run.label);
        for s in &run.samples {
            line.clear();
            let values = history_values(s);
            // The edges (the last three values) are empty fields while the tread is off the
            // ground.
            for (i, x) in values[..HISTORY_COLUMNS.len() - 3].iter().enumerate() {
                if i > 0 {
                    line.push(',');
                }
                line.push_str(&csv_number(*x));
            }
            match s.edges {
                Some(e) => {
                    let _ = write!(
                        line,
                        ",{},{},{}",
                        csv_number(e.alpha1),
                        csv_number(e.alpha2),
                        csv_number(e.contact_length)
                    );
                }
                None => line.push_str(",,,"),
            }
            let _ = writeln!(line, ",{},{label}", s.stuck);
            w.write_all(line.as_bytes())?;
        }
    }
    Ok(())
}

/// Writes the tread snapshots of every run of `sim` (header [`TREAD_HEADER`]).
pub fn tread(w: &mut dyn Write, sim: &Simulation) -> std::io::Result<()> {
    writeln!(w, "{TREAD_HEADER}")?;
    let mut line = String::with_capacity(256);
    for run in &sim.runs {
        let label = csv_field(&run.label);
        for snap in &run.snapshots {
            for j in 0..snap.phi.len() {
                line.clear();
                let p = snap.positions[j];
                let f = snap.reactions[j];
                let _ = writeln!(
                    line,
                    "{},{j},{},{},{},{},{},{},{},{},{},{},{},{label}",
                    csv_number(snap.time),
                    csv_number(snap.phi[j]),
                    csv_number(snap.u[j]),
                    csv_number(snap.v[j]),
                    csv_number(snap.w[j]),
                    csv_number(p[0]),
                    csv_number(p[1]),
                    csv_number(p[2]),
                    u8::from(snap.stuck[j]),
                    csv_number(f[0]),
                    csv_number(f[1]),
                    csv_number(f[2])
                );
                w.write_all(line.as_bytes())?;
            }
        }
    }
    Ok(())
}

/// Writes the frequency response of the sine runs of `sim` (header [`RESPONSE_HEADER`]).
pub fn response(w: &mut dyn Write, sim: &Simulation) -> std::io::Result<()> {
    writeln!(w, "{RESPONSE_HEADER}")?;
    for run in &sim.runs {
        let Some(p) = run.response else { continue };
        writeln!(
            w,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            csv_field(&run.label),
            csv_number(p.frequency),
            p.wavelength.map(csv_number).unwrap_or_default(),
            csv_number(p.load),
            csv_number(p.slip_amplitude),
            csv_number(p.f2_amplitude),
            csv_number(p.f2_mean),
            csv_number(p.gain),
            csv_number(p.cornering_stiffness),
            csv_number(p.gain_ratio),
            csv_number(p.phase_deg),
            p.periods,
            csv_number(p.window[0]),
            csv_number(p.window[1])
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_header_begins_with_the_history_columns() {
        let columns = super::HISTORY_COLUMNS.join(",");
        assert_eq!(super::HEADER, format!("{columns},stuck_nodes,run"));
    }

    use super::*;

    #[test]
    fn headers_have_units_and_match_the_rows() {
        assert_eq!(HEADER.split(',').count(), 29);
        assert!(HEADER.starts_with("time_s,x1_m,"));
        assert!(HEADER.ends_with("alpha1_rad,alpha2_rad,contact_length_m,stuck_nodes,run"));
        assert_eq!(TREAD_HEADER.split(',').count(), 14);
        assert_eq!(RESPONSE_HEADER.split(',').count(), 14);
    }
}
