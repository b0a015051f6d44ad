//! mask -> contour (and the objects of the mask).
#![no_main]
use arbitrary::Arbitrary;
use graspar_rs::{objects_from_mask, Contour, ImageView, VisionOptions};
use libfuzzer_sys::fuzz_target;

#[derive(Arbitrary, Debug)]
struct Input {
    width: u8,
    allow_border: bool,
    min_area: u8,
    bits: Vec<u8>,
}

fuzz_target!(|inp: Input| {
    let w = usize::from(inp.width % 64) + 1;
    // one bit per pixel, so small inputs still make structured masks
    let data: Vec<u8> = inp
        .bits
        .iter()
        .flat_map(|b| (0..8).map(move |k| (b >> k) & 1))
        .collect();
    let h = data.len() / w;
    if h == 0 || h > 64 {
        return;
    }
    let data = &data[..h * w];
    let Ok(view) = ImageView::new(data, h, w) else {
        return;
    };
    let opts = VisionOptions {
        allow_border: inp.allow_border,
        min_area: usize::from(inp.min_area % 32),
        ..VisionOptions::default()
    };
    let _ = Contour::from_mask(&view, &opts);
    let _ = objects_from_mask(&view, &opts);
});
