//! f64 CPU references of every op, used by the finite-difference gradient checks.
