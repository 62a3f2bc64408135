//! What a scene is a pure function of: task, demonstrator, setting, seed, frame count, size.

use std::fmt;
use std::str::FromStr;

use crate::SimError;

macro_rules! named_enum {
    ($(#[$doc:meta])* $name:ident, $kind:literal, { $($(#[$vdoc:meta])* $variant:ident => $text:literal),+ $(,)? }) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name { $($(#[$vdoc])* $variant),+ }

        impl $name {
            /// Every value, in declaration order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];
            /// The name used on the command line and in files.
            pub fn name(self) -> &'static str {
                match self { $($name::$variant => $text),+ }
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }

        impl FromStr for $name {
            type Err = SimError;
            fn from_str(s: &str) -> Result<Self, SimError> {
                match s {
                    $($text => Ok($name::$variant),)+
                    _ => Err(SimError::UnknownName {
                        kind: $kind,
                        name: s.to_string(),
                        expected: concat!($($text, " "),+),
                    }),
                }
            }
        }
    };
}

named_enum!(
    /// The manipulation task a scene shows (ALGORITHM.md §5.1, plus Edge and Rim).
    Task, "task", {
        /// A textured block carried onto a target slot (p2p).
        Sorting => "sorting",
        /// A pen pushed into its cap: tip onto opening (p2p), axis onto axis (l2l).
        Insertion => "insertion",
        /// A cloth folded so one corner lands on the opposite corner (p2p, deformable).
        Folding => "folding",
        /// A low-texture screwdriver tip brought onto a screw head (p2p).
        Screw => "screw",
        /// A tool tip brought onto the straight edge of a ruler (p2l).
        Edge => "edge",
        /// A tool tip brought onto the circular rim of a round marker (p2c).
        Rim => "rim",
    }
);

named_enum!(
    /// Who performs the demonstration.
    Demonstrator, "demonstrator", {
        /// A human hand: skin, fingers, tremor, uneven speed, overshoot, pauses.
        Human => "human",
        /// A robot gripper on an arm: grey and orange, smooth minimum-jerk motion.
        Robot => "robot",
    }
);

named_enum!(
    /// An environmental variation (ALGORITHM.md §5.2).
    Setting, "setting", {
        /// The nominal scene.
        Default => "default",
        /// A different table (background) texture.
        Background => "background",
        /// The target pose randomised.
        RandomTarget => "random-target",
        /// The camera moved and rotated, its field of view changed.
        Camera => "camera",
        /// An object passes in front of the task points for part of the video.
        Occlusion => "occlusion",
        /// The object leaves the frame and comes back.
        OutOfView => "out-of-view",
        /// A spotlight is added and the sensor gain changed.
        Illumination => "illumination",
    }
);

/// Largest accepted image side, pixels.
pub const MAX_SIDE: u32 = 4096;
/// Smallest accepted image side, pixels.
pub const MIN_SIDE: u32 = 32;
/// Largest accepted frame count.
pub const MAX_FRAMES: u32 = 100_000;

/// Everything a scene is a function of.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct SceneSpec {
    /// The task.
    pub task: Task,
    /// The demonstrator.
    pub demonstrator: Demonstrator,
    /// The setting.
    pub setting: Setting,
    /// Seed of every random choice.
    pub seed: u64,
    /// Number of frames.
    pub frames: u32,
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
}

impl SceneSpec {
    /// A 640×480, 150-frame scene.
    pub fn new(task: Task, demonstrator: Demonstrator, setting: Setting, seed: u64) -> Self {
        Self { task, demonstrator, setting, seed, frames: 150, width: 640, height: 480 }
    }

    /// Refuses zero or too many frames and absurd image sizes.
    pub fn validate(&self) -> Result<(), SimError> {
        if self.frames < 2 || self.frames > MAX_FRAMES {
            return Err(SimError::InvalidSpec(format!(
                "frames must be between 2 and {MAX_FRAMES}, got {}",
                self.frames
            )));
        }
        for (side, value) in [("width", self.width), ("height", self.height)] {
            if !(MIN_SIDE..=MAX_SIDE).contains(&value) {
                return Err(SimError::InvalidSpec(format!(
                    "{side} must be between {MIN_SIDE} and {MAX_SIDE} pixels, got {value}"
                )));
            }
        }
        let aspect = self.width as f64 / self.height as f64;
        if !(0.25..=4.0).contains(&aspect) {
            return Err(SimError::InvalidSpec(format!(
                "aspect ratio {}x{} is outside 1:4..4:1",
                self.width, self.height
            )));
        }
        Ok(())
    }
}

/// Parses `WxH` (e.g. `640x480`).
pub fn parse_size(text: &str) -> Result<(u32, u32), SimError> {
    let bad = || SimError::InvalidSpec(format!("size must look like 640x480, got '{text}'"));
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    Ok((w.trim().parse().map_err(|_| bad())?, h.trim().parse().map_err(|_| bad())?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for t in Task::ALL {
            assert_eq!(t.name().parse::<Task>().unwrap(), *t);
        }
        for s in Setting::ALL {
            assert_eq!(s.name().parse::<Setting>().unwrap(), *s);
        }
        assert_eq!("robot".parse::<Demonstrator>().unwrap(), Demonstrator::Robot);
        let err = "juggling".parse::<Task>().unwrap_err().to_string();
        assert!(err.contains("unknown task 'juggling'") && err.contains("sorting"), "{err}");
    }

    #[test]
    fn bad_specs_are_refused() {
        let ok = SceneSpec::new(Task::Sorting, Demonstrator::Human, Setting::Default, 1);
        assert!(ok.validate().is_ok());
        assert!(SceneSpec { frames: 0, ..ok.clone() }.validate().is_err());
        assert!(SceneSpec { width: 100_000, ..ok.clone() }.validate().is_err());
        assert!(SceneSpec { width: 4000, height: 40, ..ok.clone() }.validate().is_err());
        assert_eq!(parse_size("320x240").unwrap(), (320, 240));
        assert!(parse_size("320").is_err());
        assert!(parse_size("ax240").is_err());
    }
}
