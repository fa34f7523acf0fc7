use crate::Failure;
use crate::cli::DiffArgs;
use glint_io::metrics::compare;
use glint_io::read_png;

pub fn run(args: &DiffArgs) -> Result<(), Failure> {
    let first = read_png(&args.first).map_err(|error| Failure::Input(format!("glint: error: {error}")))?;
    let second = read_png(&args.second).map_err(|error| Failure::Input(format!("glint: error: {error}")))?;
    let Some(difference) = compare(&first, &second, args.threshold) else {
        return Err(Failure::Input(format!(
            "glint: error: the images differ in size: {}x{} and {}x{}",
            first.width, first.height, second.width, second.height
        )));
    };
    println!(
        "psnr {:.2} dB, mse {:.4}, max difference {}/255, {:.3}% of pixels differ by more than {}/255",
        difference.psnr,
        difference.mse,
        difference.max_difference,
        100.0 * difference.share_over_threshold,
        args.threshold
    );
    match args.min_psnr {
        Some(minimum) if difference.psnr < minimum => {
            Err(Failure::Runtime(format!("PSNR {:.2} dB is below {minimum} dB", difference.psnr)))
        }
        _ => Ok(()),
    }
}
