"""Built-in plugin log_mcap (placeholder)."""
