"""Built-in plugin taxonomy_grasp (placeholder)."""
