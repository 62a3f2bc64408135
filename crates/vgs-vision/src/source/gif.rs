//! Animated GIF files as a frame sequence.
//!
//! Decisions: frames come out fully composited (GIF disposal applied by `image`'s decoder), as
//! RGB: pixels left transparent on the canvas become black. The number of frames is not known
//! before decoding. A GIF with no frame at all is [`VisionError::NoFrames`]; a bad header fails at
//! [`open`](super::open); a frame that fails to decode is [`VisionError::Decode`] naming it.

use super::RawFrames;
use crate::VisionError;
use image::codecs::gif::GifDecoder;
use image::{AnimationDecoder, Frames, RgbImage};
use std::fs::File;
use std::io::BufReader;
use std::path::{Path, PathBuf};

/// The frames of one GIF file, decoded lazily.
pub(crate) struct GifFrames {
    path: PathBuf,
    frames: Frames<'static>,
    decoded: usize,
    ended: bool,
}

impl GifFrames {
    /// Opens the file and reads the GIF header.
    pub(crate) fn open(path: &Path) -> Result<Self, VisionError> {
        let file = File::open(path).map_err(|e| VisionError::io(path, e))?;
        let decoder = GifDecoder::new(BufReader::new(file)).map_err(|source| VisionError::Decode {
            path: path.to_path_buf(),
            frame: 0,
            source,
        })?;
        Ok(GifFrames { path: path.to_path_buf(), frames: decoder.into_frames(), decoded: 0, ended: false })
    }
}

impl RawFrames for GifFrames {
    fn next_frame(&mut self) -> Option<Result<RgbImage, VisionError>> {
        if self.ended {
            return None;
        }
        match self.frames.next() {
            None => {
                self.ended = true;
                if self.decoded == 0 {
                    return Some(Err(VisionError::NoFrames {
                        path: self.path.clone(),
                        detail: "the GIF holds no image".into(),
                    }));
                }
                None
            }
            Some(Err(source)) => {
                self.ended = true;
                Some(Err(VisionError::Decode { path: self.path.clone(), frame: self.decoded, source }))
            }
            Some(Ok(frame)) => {
                self.decoded += 1;
                let rgba = frame.into_buffer();
                Some(Ok(image::DynamicImage::ImageRgba8(rgba).into_rgb8()))
            }
        }
    }

    fn len_hint(&self) -> Option<usize> {
        None
    }

    fn current_path(&self) -> PathBuf {
        self.path.clone()
    }
}
