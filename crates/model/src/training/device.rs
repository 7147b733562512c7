//! The compute device a config asks for: Burn's `flex` CPU backend, or Vulkan (wgpu) with the
//! `gpu` feature.

#[cfg(not(feature = "gpu"))]
use crate::error::ModelError;
use crate::error::Result;
use burn::prelude::Device;
use serde::{Deserialize, Serialize};

/// Compute device of a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DeviceChoice {
    /// Burn's `flex` CPU backend.
    Cpu,
    /// Burn's Vulkan (wgpu) backend; needs the crate's `gpu` feature.
    Gpu,
}

/// The plain (inference) device for a choice; refused when this build cannot provide it.
pub fn inference_device(choice: DeviceChoice) -> Result<Device> {
    match choice {
        DeviceChoice::Cpu => Ok(Device::flex()),
        DeviceChoice::Gpu => gpu_device(),
    }
}

/// The autodiff (training) device for a choice.
pub fn training_device(choice: DeviceChoice) -> Result<Device> {
    Ok(inference_device(choice)?.autodiff())
}

#[cfg(feature = "gpu")]
fn gpu_device() -> Result<Device> {
    Ok(Device::vulkan(burn::prelude::DeviceKind::DefaultDevice))
}

#[cfg(not(feature = "gpu"))]
fn gpu_device() -> Result<Device> {
    Err(ModelError::Device(
        "device = \"gpu\" needs kinediff built with `--features gpu` (Burn's Vulkan backend); use device = \"cpu\""
            .into(),
    ))
}

/// A tensor's values read back to the host as f32.
pub(crate) fn host<const D: usize>(t: burn::prelude::Tensor<D>) -> Result<Vec<f32>> {
    t.try_into_vec_as::<f32>()
        .map_err(|e| crate::error::ModelError::Invalid(format!("reading a tensor back failed: {e:?}")))
}
