return Lintel.Cli.LintelCli.Run(args, Console.Out, Console.Error);
