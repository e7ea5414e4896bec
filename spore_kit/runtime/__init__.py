"""Infrastructure apart from the model: code generation and devices, shared buffers, caches,
checkpoints and result files. The domain modules (rules, tasks, sensors, ...) use it."""
