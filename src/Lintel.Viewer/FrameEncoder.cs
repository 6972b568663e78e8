using System.Buffers.Binary;
using System.Numerics;
using Lintel.Visibility;
using Lintel.World;
using Lintel.World.Cells;

namespace Lintel.Viewer;

/// <summary>What a frame says about the session's own body, beside the plan (for the HUD and the camera).</summary>
/// <param name="Cell">The body's physics cell.</param>
/// <param name="EyeCell">The eye's cell, PView's root (carried from the body's by the first-person camera).</param>
/// <param name="JumpCharge">How far the held jump is charged, 0…1.</param>
/// <param name="Charging">The jump key is held and charging.</param>
internal readonly record struct FrameBody(uint Tick, CellId Cell, CellId EyeCell, Vector3 Position, float Yaw, bool OnWalkable, bool InContact, float JumpCharge, bool Charging, uint PViewNanoseconds);

/// <summary>Names the bodies of a frame: the wire id of the session owning a body, and its heading.</summary>
internal interface IBodyDirectory
{
    bool TryGetBody(object? owner, out ushort id, out float yaw);
}

/// <summary>
/// The binary frame message (docs/viewer-protocol.md): a header with the session's body and camera, then the
/// plan's steps in draw order, each with its exact region (convex polygons, vertices as signed 16-bit NDC) and its
/// objects — a cell's statics by count (the page holds the cell's list), bodies one by one. Little-endian.
/// Encodes into its own buffer, which grows only when a frame is larger than any before: no allocation once warm.
/// </summary>
internal sealed class FrameEncoder
{
    public const byte FrameMessage = 1;
    public const byte FormatVersion = 2;
    public const float NdcScale = 32767f;

    /// <summary>Step kinds on the wire.</summary>
    public const byte StepLandscape = 0, StepClearDepth = 1, StepCell = 2;

    private byte[] _buffer = new byte[4096];
    private int _length;

    public ReadOnlySpan<byte> Frame => _buffer.AsSpan(0, _length);

    public ReadOnlyMemory<byte> FrameMemory => _buffer.AsMemory(0, _length);

    /// <param name="bodies">Names each body on the wire (its session's number) and gives its heading.</param>
    public int Encode(FramePlanBuffer plan, in FrameBody body, IBodyDirectory bodies)
    {
        _length = 0;
        var camera = plan.Camera;
        U8(FrameMessage);
        U8(FormatVersion);
        ushort flags = (ushort)((plan.LandscapeDrawn ? 1 : 0) | (body.OnWalkable ? 2 : 0) | (body.InContact ? 4 : 0) | (body.Charging ? 8 : 0));
        U16(flags);
        U32(body.Tick);
        U32(body.Cell.Value);
        V3(body.Position);
        F32(body.Yaw);
        U32(body.PViewNanoseconds);
        U32(body.EyeCell.Value);
        U8((byte)MathF.Round(Math.Clamp(body.JumpCharge, 0f, 1f) * 255));
        U16(camera.Landblock);
        V3(camera.Eye);
        F32(camera.YawDegrees);
        F32(camera.PitchDegrees);
        F32(camera.FovYDegrees);
        var stats = plan.Stats;
        U16((ushort)Math.Min(stats.CellsVisited, ushort.MaxValue));
        U16((ushort)Math.Min(stats.PortalsTested, ushort.MaxValue));
        var steps = plan.Steps;
        U16((ushort)steps.Length);
        foreach (ref readonly var step in steps)
        {
            switch (step.Kind)
            {
                case PlanStepKind.Landscape: U8(StepLandscape); break;
                case PlanStepKind.ClearDepth: U8(StepClearDepth); break;
                default:
                    U8(StepCell);
                    U32(step.Cell.Value);
                    break;
            }
            U8((byte)Math.Min(step.PolygonCount, byte.MaxValue));
            for (int p = step.FirstPolygon, end = step.FirstPolygon + Math.Min(step.PolygonCount, byte.MaxValue); p < end; p++)
            {
                var poly = plan.Polygon(p);
                int n = Math.Min(poly.Length, byte.MaxValue);
                U8((byte)n);
                for (int i = 0; i < n; i++)
                {
                    I16(Ndc(poly[i].X));
                    I16(Ndc(poly[i].Y));
                }
            }
            if (step.Kind != PlanStepKind.ClearDepth) Objects(plan.Objects(step), step.Kind == PlanStepKind.Landscape, bodies);
        }
        return _length;
    }

    /// <summary>
    /// Statics as runs of (landblock, count) — a cell step's are its cell's statics in order, a landscape step's each
    /// landblock's outdoor statics in order — then the bodies.
    /// </summary>
    private void Objects(ReadOnlySpan<CellObject> objects, bool landscape, IBodyDirectory bodies)
    {
        int runsAt = _length;
        U8(0);
        int runs = 0;
        for (int i = 0; i < objects.Length;)
        {
            if (objects[i].Kind != CellObjectKind.Static)
            {
                i++;
                continue;
            }
            ushort lb = objects[i].Landblock;
            int n = 0;
            while (i < objects.Length && objects[i].Kind == CellObjectKind.Static && objects[i].Landblock == lb)
            {
                n++;
                i++;
            }
            if (landscape) U16(lb);
            U16((ushort)Math.Min(n, ushort.MaxValue));
            runs++;
        }
        _buffer[runsAt] = (byte)Math.Min(runs, byte.MaxValue);

        int bodiesAt = _length;
        U8(0);
        int count = 0;
        foreach (ref readonly var o in objects)
        {
            if (o.Kind != CellObjectKind.Body || count == byte.MaxValue || !bodies.TryGetBody(o.Owner, out ushort id, out float yaw)) continue;
            // A body shadowed into two of the step's cells (the landscape step holds every land cell: one standing on
            // a cell line is in both) is one body on the wire.
            if (Listed(bodiesAt + 1, count, id)) continue;
            U16(id);
            U16(o.Landblock);
            V3(o.Frame.Origin);
            F32(yaw);
            count++;
        }
        _buffer[bodiesAt] = (byte)count;
    }

    /// <summary>The step's first <paramref name="count"/> bodies, written from <paramref name="at"/>, include <paramref name="id"/>.</summary>
    private bool Listed(int at, int count, ushort id)
    {
        for (int k = 0; k < count; k++)
            if (BinaryPrimitives.ReadUInt16LittleEndian(_buffer.AsSpan(at + k * BodyBytes)) == id) return true;
        return false;
    }

    /// <summary>A body on the wire: id, landblock, position, heading.</summary>
    private const int BodyBytes = 2 + 2 + 12 + 4;

    private static short Ndc(float v) => (short)MathF.Round(Math.Clamp(v, -1f, 1f) * NdcScale);

    private Span<byte> Take(int n)
    {
        if (_length + n > _buffer.Length) Array.Resize(ref _buffer, Math.Max(_buffer.Length * 2, _length + n));
        var s = _buffer.AsSpan(_length, n);
        _length += n;
        return s;
    }

    private void U8(byte v) => Take(1)[0] = v;

    private void U16(ushort v) => BinaryPrimitives.WriteUInt16LittleEndian(Take(2), v);

    private void I16(short v) => BinaryPrimitives.WriteInt16LittleEndian(Take(2), v);

    private void U32(uint v) => BinaryPrimitives.WriteUInt32LittleEndian(Take(4), v);

    private void F32(float v) => BinaryPrimitives.WriteSingleLittleEndian(Take(4), v);

    private void V3(Vector3 v)
    {
        F32(v.X);
        F32(v.Y);
        F32(v.Z);
    }
}
