from overfomo.cli import main

raise SystemExit(main())
