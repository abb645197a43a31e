"""One module per `predstereo` subcommand, each with `register(subparsers)`."""
