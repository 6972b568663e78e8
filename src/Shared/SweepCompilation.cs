using System.Runtime.CompilerServices;

namespace Lintel;

/// <summary>
/// How the JIT compiles the sweep's per-transition methods (linked into Lintel.World, Lintel.Physics and
/// Lintel.Scenarios). With the runtime's defaults a method runs unoptimised (tier 0, no inlining) until it has been
/// called often enough and the background compiler has recompiled it, twice with dynamic PGO: a fresh process ran its
/// first 100,000 transitions 5–8× slower than a warm one. The sweep's methods are instead compiled fully optimised
/// on their first call, and the small ones they call are inlined into them, as dynamic PGO would inline them on the
/// hot path. The price: these methods get no dynamic PGO, and the warm walk runs 3–4.5 % below the PGO build's in quiet side-by-side pairs (its interface calls on cell data are not devirtualised). Measured with `lintel bench walk --cold`
/// (docs/benchmarks.md, "Cold start"). Nothing else changes: a command that never walks compiles none of them.
/// </summary>
internal static class SweepCompilation
{
    /// <summary>A method of the sweep: compiled fully optimised on its first call, never at tier 0.</summary>
    public const MethodImplOptions Hot = MethodImplOptions.AggressiveOptimization;

    /// <summary>A small method the sweep calls on its hot path: inlined into its optimised callers, and compiled optimised where it is not.</summary>
    public const MethodImplOptions HotInline = MethodImplOptions.AggressiveOptimization | MethodImplOptions.AggressiveInlining;
}
