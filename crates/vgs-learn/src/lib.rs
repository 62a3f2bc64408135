//! placeholder
pub mod adam;
pub mod checkpoint;
pub mod data;
pub mod diagnose;
pub mod error;
pub mod infer;
pub mod inmaxent;
pub mod objective;
pub mod skill;
pub mod train;
