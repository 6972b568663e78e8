using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A building in a <see cref="LandBlockInfo"/>: u32 model id, Frame, u32 NumLeaves, u32 portal count, portals.
/// </summary>
public sealed class BuildInfo
{
    /// <summary>Smallest serialised size (no portals).</summary>
    public const int MinSize = 40;

    /// <summary>GfxObj or Setup id of the building shell.</summary>
    public uint ModelId { get; set; }

    /// <summary>Placement in landblock coordinates.</summary>
    public Frame Frame { get; set; } = Frame.Identity;

    /// <summary>Meaning unknown to both public readers; kept raw (EoR example: 127).</summary>
    public uint NumLeaves { get; set; }

    /// <summary>Portals from the shell into the interior cells.</summary>
    public List<BuildingPortal> Portals { get; set; } = [];

    public static BuildInfo Read(ref DatReader reader)
    {
        var info = new BuildInfo
        {
            ModelId = reader.ReadUInt32("building model id"),
            Frame = reader.ReadFrame(),
            NumLeaves = reader.ReadUInt32("building NumLeaves"),
        };
        int n = reader.ReadCount32(BuildingPortal.MinSize, "building portal count");
        var portals = new List<BuildingPortal>(n);
        for (int i = 0; i < n; i++)
            portals.Add(BuildingPortal.Read(ref reader));
        info.Portals = portals;
        return info;
    }

    public void Write(DatWriter writer)
    {
        ArgumentNullException.ThrowIfNull(writer);
        var portals = Portals ?? [];
        writer.WriteUInt32(ModelId);
        writer.WriteFrame(Frame);
        writer.WriteUInt32(NumLeaves);
        writer.WriteUInt32((uint)portals.Count);
        foreach (var p in portals)
            p.Write(writer);
    }
}
