//! `tyre plot KIND`: computes the picture's data ([`crate::figures`]) and draws it with
//! [`tyre_output::plot`] (SVG or PNG by `--out`'s extension).

use tyre::steady::RollingTyre;
use tyre::Reading;
use tyre_output::plot::Format;

use crate::cli::PlotArgs;
use crate::error::Failure;
use crate::figures::picture;
use crate::inputs::{commit, load_tyre_with_law, output_file};

/// Runs `tyre plot`.
pub fn run(args: &PlotArgs) -> Result<(), Failure> {
    let format = Format::from_path(&args.out).map_err(Failure::Usage)?;
    let file = output_file("--out", &args.out, &["svg", "png"])?;
    let tyre = load_tyre_with_law(&args.tyre, args.point.model.sidewall)?;
    let reading = Reading::from(args.tyre.reading);
    let rolling = RollingTyre::new(&tyre, reading);
    let size = args.size.map(|s| (s.width, s.height));
    let picture = picture(args, &tyre, &rolling)?;
    picture
        .render(file.temp_path(), format, size)
        .map_err(|e| {
            Failure::Other(anyhow::anyhow!(
                "cannot draw the picture {}: {e}",
                args.out.display()
            ))
        })?;
    commit(file)
}
