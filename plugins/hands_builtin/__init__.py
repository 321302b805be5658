"""Built-in plugin hands_builtin (placeholder)."""
