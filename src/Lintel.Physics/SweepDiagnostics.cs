using System.Numerics;
using Lintel.World;

namespace Lintel.Physics;

/// <summary>
/// A read-only look at a body's last sweep, for captures and tools: what was asked, how many sub-steps ran, where
/// the last sub-step's collision left the candidate, and the cell array it collided against. Valid until the next
/// tick or placement; reading it allocates nothing. A body only a <see cref="BodyCrowd"/> has placed and stepped has
/// run no sweep of its own: it reads as a sweep that never ran (defaults, no sub-steps, no cells).
/// </summary>
public sealed class SweepDiagnostics
{
    private readonly PhysicsBody _body;

    internal SweepDiagnostics(PhysicsBody body) => _body = body;

    private Transition? _t => _body.OwnTransitionIfMade;

    /// <summary>Whether the last quantum ran the body's own transition (false when the body did not move, or a crowd ticked it).</summary>
    public bool Ran { get; internal set; }

    /// <summary>Where the sweep started.</summary>
    public Position Begin => _t?.SpherePath.BeginPos ?? default;

    /// <summary>Where the sweep was asked to go.</summary>
    public Position Requested => _t?.SpherePath.EndPos ?? default;

    /// <summary>The requested offset, in the start's landblock frame.</summary>
    public Vector3 RequestedOffset => _t is { } t ? t.SpherePath.BeginPos.OffsetTo(t.SpherePath.EndPos) : Vector3.Zero;

    /// <summary>Sub-steps the sweep ran.</summary>
    public int SubSteps => _t?.StepsTaken ?? 0;

    /// <summary>
    /// The candidate as the last sub-step's collision left it, before it was accepted or pushed back (a pushed-back
    /// candidate is what membership never sees).
    /// </summary>
    public Position Probe => _t?.FinalCheckPos ?? default;

    /// <summary>The cell the sweep carried to its end (retail <c>sphere_path.curr_cell</c>).</summary>
    public CellId SweptCell => _t?.SpherePath.CurCell?.Id ?? CellId.None;

    /// <summary>
    /// Cells in the cell array the sweep used (what the body is shadowed into), blocked or not: a sweep that could not
    /// move at all reports the cells round the position it kept, its own cell among them.
    /// </summary>
    public int CellArrayCount => _t?.CellArrayUsed().Count ?? 0;

    /// <summary>One cell of that cell array.</summary>
    /// <exception cref="ArgumentOutOfRangeException"><paramref name="index"/> is outside [0, <see cref="CellArrayCount"/>).</exception>
    public CellId CellArrayAt(int index) => _t is { } t
        ? t.CellArrayUsed()[index].Id
        : throw new ArgumentOutOfRangeException(nameof(index), index, "the body has run no sweep of its own: its cell array is empty");
}
