from dexonomy_core.cli.app import main

main()
