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
public sealed class Setup : IDatRecord<Setup>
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

    public static Setup Read(ref DatReader reader)
    {
        var s = new Setup
        {
            Id = reader.ReadUInt32("Setup id"),
            Flags = (SetupFlags)reader.ReadUInt32("Setup flags"),
        };

        int numParts = reader.ReadCount32(4, "Setup part count");
        var parts = new List<uint>(numParts);
        for (int i = 0; i < numParts; i++)
            parts.Add(reader.ReadUInt32("Setup part GfxObj id"));
        s.Parts = parts;

        if ((s.Flags & SetupFlags.HasParent) != 0)
        {
            reader.CheckCount(numParts, 4, "Setup parent indices");
            var parents = new List<uint>(numParts);
            for (int i = 0; i < numParts; i++)
                parents.Add(reader.ReadUInt32("Setup parent index"));
            s.ParentIndices = parents;
        }

        if ((s.Flags & SetupFlags.HasDefaultScale) != 0)
        {
            reader.CheckCount(numParts, 12, "Setup default scales");
            var scales = new List<Vector3>(numParts);
            for (int i = 0; i < numParts; i++)
                scales.Add(reader.ReadVector3());
            s.DefaultScales = scales;
        }

        s.HoldingLocations = ReadLocations(ref reader, "Setup holding location count");
        s.ConnectionPoints = ReadLocations(ref reader, "Setup connection point count");

        int numPlacements = reader.ReadCountSigned32(AnimationFrame.MinSize(numParts) + 4, "Setup placement frame count");
        var placements = new List<PlacementFrame>(numPlacements);
        for (int i = 0; i < numPlacements; i++)
        {
            uint key = reader.ReadUInt32("Setup placement key");
            placements.Add(new PlacementFrame { Placement = key, AnimationFrame = AnimationFrame.Read(ref reader, numParts) });
        }
        s.PlacementFrames = placements;

        int numCyl = reader.ReadCount32(20, "Setup cylsphere count");
        var cyl = new List<CylSphere>(numCyl);
        for (int i = 0; i < numCyl; i++)
            cyl.Add(reader.ReadCylSphere());
        s.CylSpheres = cyl;

        int numSpheres = reader.ReadCount32(16, "Setup sphere count");
        var spheres = new List<DatSphere>(numSpheres);
        for (int i = 0; i < numSpheres; i++)
            spheres.Add(reader.ReadSphere());
        s.Spheres = spheres;

        s.Height = reader.ReadSingle("Setup height");
        s.Radius = reader.ReadSingle("Setup radius");
        s.StepUpHeight = reader.ReadSingle("Setup step-up height");
        s.StepDownHeight = reader.ReadSingle("Setup step-down height");
        s.SortingSphere = reader.ReadSphere();
        s.SelectionSphere = reader.ReadSphere();

        int numLights = reader.ReadCountSigned32(SetupLight.Size, "Setup light count");
        var lights = new List<SetupLight>(numLights);
        for (int i = 0; i < numLights; i++)
            lights.Add(SetupLight.Read(ref reader));
        s.Lights = lights;

        s.DefaultAnimation = reader.ReadUInt32("Setup default animation");
        s.DefaultScript = reader.ReadUInt32("Setup default script");
        s.DefaultMotionTable = reader.ReadUInt32("Setup default motion table");
        s.DefaultSoundTable = reader.ReadUInt32("Setup default sound table");
        s.DefaultScriptTable = reader.ReadUInt32("Setup default script table");
        return s;
    }

    private static List<SetupLocation> ReadLocations(ref DatReader reader, string what)
    {
        int n = reader.ReadCountSigned32(SetupLocation.Size, what);
        var list = new List<SetupLocation>(n);
        for (int i = 0; i < n; i++)
            list.Add(SetupLocation.Read(ref reader));
        return list;
    }

    /// <summary>
    /// Writes the record. Throws <see cref="InvalidOperationException"/> if the per-part lists do not match
    /// <see cref="Parts"/> (parent indices / scales when their flag is set, every placement frame).
    /// </summary>
    public void Write(DatWriter writer)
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

        writer.WriteUInt32(Id);
        writer.WriteUInt32((uint)Flags);
        writer.WriteUInt32((uint)numParts);
        foreach (var id in Parts)
            writer.WriteUInt32(id);
        if (hasParent)
        {
            foreach (var p in ParentIndices)
                writer.WriteUInt32(p);
        }
        if (hasScale)
        {
            foreach (var v in DefaultScales)
                writer.WriteVector3(v);
        }

        writer.WriteInt32(HoldingLocations.Count);
        foreach (var l in HoldingLocations)
            l.Write(writer);
        writer.WriteInt32(ConnectionPoints.Count);
        foreach (var l in ConnectionPoints)
            l.Write(writer);

        writer.WriteInt32(PlacementFrames.Count);
        foreach (var p in PlacementFrames)
        {
            writer.WriteUInt32(p.Placement);
            p.AnimationFrame.Write(writer);
        }

        writer.WriteUInt32((uint)CylSpheres.Count);
        foreach (var c in CylSpheres)
            writer.WriteCylSphere(c);
        writer.WriteUInt32((uint)Spheres.Count);
        foreach (var sp in Spheres)
            writer.WriteSphere(sp);

        writer.WriteSingle(Height);
        writer.WriteSingle(Radius);
        writer.WriteSingle(StepUpHeight);
        writer.WriteSingle(StepDownHeight);
        writer.WriteSphere(SortingSphere);
        writer.WriteSphere(SelectionSphere);

        writer.WriteInt32(Lights.Count);
        foreach (var l in Lights)
            l.Write(writer);

        writer.WriteUInt32(DefaultAnimation);
        writer.WriteUInt32(DefaultScript);
        writer.WriteUInt32(DefaultMotionTable);
        writer.WriteUInt32(DefaultSoundTable);
        writer.WriteUInt32(DefaultScriptTable);
    }
}

/// <summary>
/// One entry of a Setup's holding-location or connection-point table: i32 key (DRW "ParentLocation"), then the
/// LocationType (i32 part id, Frame). 36 bytes on disk.
/// </summary>
public sealed class SetupLocation
{
    public const int Size = 36;

    public int Key { get; set; }

    /// <summary>Index of the part the location is relative to.</summary>
    public int PartId { get; set; }

    public Frame Frame { get; set; } = Frame.Identity;

    public static SetupLocation Read(ref DatReader reader) => new()
    {
        Key = reader.ReadInt32("location key"),
        PartId = reader.ReadInt32("location part id"),
        Frame = reader.ReadFrame(),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteInt32(Key);
        writer.WriteInt32(PartId);
        writer.WriteFrame(Frame);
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
public sealed class SetupLight
{
    public const int Size = 48;

    public int Key { get; set; }

    public Frame ViewSpaceLocation { get; set; } = Frame.Identity;

    public ColorArgb Color { get; set; }

    public float Intensity { get; set; }

    public float Falloff { get; set; }

    public float ConeAngle { get; set; }

    public static SetupLight Read(ref DatReader reader) => new()
    {
        Key = reader.ReadInt32("light key"),
        ViewSpaceLocation = reader.ReadFrame(),
        Color = reader.ReadColor(),
        Intensity = reader.ReadSingle("light intensity"),
        Falloff = reader.ReadSingle("light falloff"),
        ConeAngle = reader.ReadSingle("light cone angle"),
    };

    public void Write(DatWriter writer)
    {
        writer.WriteInt32(Key);
        writer.WriteFrame(ViewSpaceLocation);
        writer.WriteColor(Color);
        writer.WriteSingle(Intensity);
        writer.WriteSingle(Falloff);
        writer.WriteSingle(ConeAngle);
    }
}
