"""Built-in dexonomy plugins, each registered by entry point exactly like a third-party one."""
