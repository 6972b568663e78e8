using BenchmarkDotNet.Running;

BenchmarkSwitcher.FromAssembly(typeof(Lintel.Benchmarks.DatBenchmarks).Assembly).Run(args);
