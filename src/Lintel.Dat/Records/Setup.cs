using System.Numerics;
using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>Setup flags. Only 0x1 and 0x2 change the layout; all 32 bits are kept as read.</summary>
[Flags]
public enum SetupFlags : uint
{
    None = 0,

    /// <summary>A ParentIndex per part follows the part ids.</summary>
    HasParent = 0x1,

    /// <summary>A DefaultScale (Vector3) per part follows.</summary>
    HasDefaultScale = 0x2,

    /// <summary>No data in the file.</summary>
    AllowFreeHeading = 0x4,

    /// <summary>No data in the file.</summary>
    HasPhysicsBsp = 0x8,
}

/// <summary>
/// A Setup (0x02……): a multi-part object. Parts and their attachment, placement frames, the collision shape
/// (cylspheres / spheres, Height, Radius, StepUp/StepDown heights), lights and default ids. Keyed tables are kept
/// as lists in file order.
/// </summary>
public sealed class Setup : IDatRecord<Setup>, IDatTransferable<Setup>
{
    public uint Id { get; set; }

    /// <summary>The raw flags word.</summary>
    public SetupFlags Flags { get; set; }

    /// <summary>GfxObj ids (0x01……), one per part. Their count is NumParts.</summary>
    public List<uint> Parts { get; set; } = [];

    /// <summary>Present iff <see cref="SetupFlags.HasParent"/>: one entry per part.</summary>
    public List<uint> ParentIndices { get; set; } = [];

    /// <summary>Present iff <see cref="SetupFlags.HasDefaultScale"/>: one entry per part.</summary>
    public List<Vector3> DefaultScales { get; set; } = [];

    public List<SetupLocation> HoldingLocations { get; set; } = [];

    public List<SetupLocation> ConnectionPoints { get; set; } = [];

    /// <summary>Placement key → one frame per part plus hooks.</summary>
    public List<PlacementFrame> PlacementFrames { get; set; } = [];

    public List<CylSphere> CylSpheres { get; set; } = [];

    public List<DatSphere> Spheres { get; set; } = [];

    public float Height { get; set; }

    public float Radius { get; set; }

    public float StepUpHeight { get; set; }

    public float StepDownHeight { get; set; }

    public DatSphere SortingSphere { get; set; }

    public DatSphere SelectionSphere { get; set; }

    public List<SetupLight> Lights { get; set; } = [];

    /// <summary>Animation id (0x03……).</summary>
    public uint DefaultAnimation { get; set; }

    /// <summary>PhysicsScript id (0x33……).</summary>
    public uint DefaultScript { get; set; }

    /// <summary>MotionTable id (0x09……).</summary>
    public uint DefaultMotionTable { get; set; }

    /// <summary>SoundTable id (0x20……).</summary>
    public uint DefaultSoundTable { get; set; }

    /// <summary>PhysicsScriptTable id (0x34……).</summary>
    public uint DefaultScriptTable { get; set; }

    public static Setup Read(ref DatReader reader) => DatTransfer.Read<Setup>(ref reader);

    /// <summary>Writes the payload. Throws when the per-part lists do not match the part count and flags.</summary>
    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>
    /// The layout: u32 id, u32 flags, u32-counted u32 parts, one u32 parent index per part (HasParent), one Vector3
    /// scale per part (HasDefaultScale), i32-counted holding locations, i32-counted connection points, i32-counted
    /// (u32 key, animation frame) placements, u32-counted cylspheres, u32-counted spheres, f32 height, radius,
    /// step-up, step-down, sorting and selection spheres, i32-counted lights, then five u32 default ids.
    /// </summary>
    static Setup IDatTransferable<Setup>.Transfer(ref DatTransfer t, Setup? value)
    {
        var s = value ?? new Setup();
        if (t.IsWriting) s.CheckWritable();
        s.Id = t.U32(s.Id, "Setup id");
        s.Flags = (SetupFlags)t.U32((uint)s.Flags, "Setup flags");
        int numParts = t.Count32(s.Parts?.Count ?? 0, 4, "Setup part count");
        s.Parts = t.U32s(s.Parts, numParts, "Setup part GfxObj ids");
        if ((s.Flags & SetupFlags.HasParent) != 0)
            s.ParentIndices = t.U32s(s.ParentIndices, numParts, "Setup parent indices");
        if ((s.Flags & SetupFlags.HasDefaultScale) != 0)
            s.DefaultScales = t.Vector3s(s.DefaultScales, numParts, "Setup default scales");

        int n = t.CountSigned32(s.HoldingLocations?.Count ?? 0, SetupLocation.Size, "Setup holding location count");
        s.HoldingLocations = t.List(s.HoldingLocations, n);
        n = t.CountSigned32(s.ConnectionPoints?.Count ?? 0, SetupLocation.Size, "Setup connection point count");
        s.ConnectionPoints = t.List(s.ConnectionPoints, n);

        n = t.CountSigned32(s.PlacementFrames?.Count ?? 0, AnimationFrame.MinSize(numParts) + 4, "Setup placement frame count");
        var placements = t.IsReading ? new List<PlacementFrame>(n) : s.PlacementFrames!;
        for (int i = 0; i < n; i++)
        {
            var p = t.IsReading ? new PlacementFrame() : placements[i];
            p.Placement = t.U32(p.Placement, "Setup placement key");
            // Reading fills the new placement's own frame (its lists are replaced, not appended to).
            p.AnimationFrame = AnimationFrame.Transfer(ref t, p.AnimationFrame, numParts);
            if (t.IsReading) placements.Add(p);
        }
        s.PlacementFrames = placements;

        n = t.Count32(s.CylSpheres?.Count ?? 0, 20, "Setup cylsphere count");
        s.CylSpheres = t.CylSpheres(s.CylSpheres, n, "Setup cylspheres");
        n = t.Count32(s.Spheres?.Count ?? 0, 16, "Setup sphere count");
        s.Spheres = t.Spheres(s.Spheres, n, "Setup spheres");

        s.Height = t.F32(s.Height, "Setup height");
        s.Radius = t.F32(s.Radius, "Setup radius");
        s.StepUpHeight = t.F32(s.StepUpHeight, "Setup step-up height");
        s.StepDownHeight = t.F32(s.StepDownHeight, "Setup step-down height");
        s.SortingSphere = t.Sphere(s.SortingSphere, "Setup sorting sphere");
        s.SelectionSphere = t.Sphere(s.SelectionSphere, "Setup selection sphere");

        n = t.CountSigned32(s.Lights?.Count ?? 0, SetupLight.Size, "Setup light count");
        s.Lights = t.List(s.Lights, n);

        s.DefaultAnimation = t.U32(s.DefaultAnimation, "Setup default animation");
        s.DefaultScript = t.U32(s.DefaultScript, "Setup default script");
        s.DefaultMotionTable = t.U32(s.DefaultMotionTable, "Setup default motion table");
        s.DefaultSoundTable = t.U32(s.DefaultSoundTable, "Setup default sound table");
        s.DefaultScriptTable = t.U32(s.DefaultScriptTable, "Setup default script table");
        return s;
    }

    private void CheckWritable()
    {
        int numParts = Parts.Count;
        bool hasParent = (Flags & SetupFlags.HasParent) != 0;
        bool hasScale = (Flags & SetupFlags.HasDefaultScale) != 0;
        if (hasParent && ParentIndices.Count != numParts)
            throw new InvalidOperationException($"Setup 0x{Id:X8}: HasParent is set, so ParentIndices needs {numParts} entries (one per part), has {ParentIndices.Count}");
        if (!hasParent && ParentIndices.Count != 0)
            throw new InvalidOperationException($"Setup 0x{Id:X8}: ParentIndices has entries but the HasParent flag is clear");
        if (hasScale && DefaultScales.Count != numParts)
            throw new InvalidOperationException($"Setup 0x{Id:X8}: HasDefaultScale is set, so DefaultScales needs {numParts} entries (one per part), has {DefaultScales.Count}");
        if (!hasScale && DefaultScales.Count != 0)
            throw new InvalidOperationException($"Setup 0x{Id:X8}: DefaultScales has entries but the HasDefaultScale flag is clear");
        foreach (var p in PlacementFrames)
        {
            if (p.AnimationFrame.Frames.Count != numParts)
                throw new InvalidOperationException($"Setup 0x{Id:X8}: placement 0x{p.Placement:X} has {p.AnimationFrame.Frames.Count} frames, needs one per part ({numParts})");
        }
    }
}

/// <summary>
/// One entry of a Setup's holding-location or connection-point table: i32 key (DRW "ParentLocation"), then the
/// LocationType (i32 part id, Frame). 36 bytes on disk.
/// </summary>
public sealed class SetupLocation : IDatTransferable<SetupLocation>
{
    public const int Size = 36;

    public int Key { get; set; }

    /// <summary>Index of the part the location is relative to.</summary>
    public int PartId { get; set; }

    public Frame Frame { get; set; } = Frame.Identity;

    public static SetupLocation Read(ref DatReader reader) => DatTransfer.Read<SetupLocation>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: i32 key, i32 part id, Frame (36 bytes).</summary>
    static SetupLocation IDatTransferable<SetupLocation>.Transfer(ref DatTransfer t, SetupLocation? value)
    {
        var l = value ?? new SetupLocation();
        l.Key = t.I32(l.Key, "location key");
        l.PartId = t.I32(l.PartId, "location part id");
        l.Frame = t.Frame(l.Frame, "location frame");
        return l;
    }
}

/// <summary>One placement of a Setup: u32 placement key, then an <see cref="Records.AnimationFrame"/>.</summary>
public sealed class PlacementFrame
{
    /// <summary>The placement key (DRW "Placement" enum: 0 = Default, ...).</summary>
    public uint Placement { get; set; }

    public AnimationFrame AnimationFrame { get; set; } = new();
}

/// <summary>
/// One entry of a Setup's light table: i32 key, then LightInfo (Frame, ColorARGB, f32 intensity, falloff, cone
/// angle). 48 bytes on disk.
/// </summary>
public sealed class SetupLight : IDatTransferable<SetupLight>
{
    public const int Size = 48;

    public int Key { get; set; }

    public Frame ViewSpaceLocation { get; set; } = Frame.Identity;

    public ColorArgb Color { get; set; }

    public float Intensity { get; set; }

    public float Falloff { get; set; }

    public float ConeAngle { get; set; }

    public static SetupLight Read(ref DatReader reader) => DatTransfer.Read<SetupLight>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: i32 key, Frame, ColorARGB, f32 intensity, falloff, cone angle (48 bytes).</summary>
    static SetupLight IDatTransferable<SetupLight>.Transfer(ref DatTransfer t, SetupLight? value)
    {
        var l = value ?? new SetupLight();
        l.Key = t.I32(l.Key, "light key");
        l.ViewSpaceLocation = t.Frame(l.ViewSpaceLocation, "light location");
        l.Color = t.Color(l.Color, "light colour");
        l.Intensity = t.F32(l.Intensity, "light intensity");
        l.Falloff = t.F32(l.Falloff, "light falloff");
        l.ConeAngle = t.F32(l.ConeAngle, "light cone angle");
        return l;
    }
}
