//! The physics of one step: the equations of motion ([`derivative`]), the integrators
//! ([`integrate`], [`attitude_step`]) and the stored per-vehicle state ([`state`]).

pub mod attitude_step;
pub mod derivative;
pub mod integrate;
pub mod state;
