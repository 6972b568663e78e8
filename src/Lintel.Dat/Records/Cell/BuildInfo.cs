using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// A building in a <see cref="LandBlockInfo"/>: u32 model id, Frame, u32 NumLeaves, u32 portal count, portals.
/// </summary>
public sealed class BuildInfo : IDatTransferable<BuildInfo>
{
    /// <summary>A building with no portals.</summary>
    public BuildInfo()
    {
        Portals = [];
    }

#pragma warning disable CS8618 // the reading constructor: the transfer assigns every list before the record is returned
    private BuildInfo(Unread _)
    {
    }
#pragma warning restore CS8618

    /// <summary>Smallest serialised size (no portals).</summary>
    public const int MinSize = 40;

    /// <summary>GfxObj or Setup id of the building shell.</summary>
    public uint ModelId { get; set; }

    /// <summary>Placement in landblock coordinates.</summary>
    public Frame Frame { get; set; } = Frame.Identity;

    /// <summary>Meaning unknown to both public readers; kept raw (EoR example: 127).</summary>
    public uint NumLeaves { get; set; }

    /// <summary>Portals from the shell into the interior cells.</summary>
    public List<BuildingPortal> Portals { get; set; }

    public static BuildInfo Read(ref DatReader reader) => DatTransfer.Read<BuildInfo>(ref reader);

    public void Write(DatWriter writer) => DatTransfer.Write(writer, this);

    /// <summary>The layout: u32 model id, Frame, u32 NumLeaves, u32-counted building portals.</summary>
    static BuildInfo IDatTransferable<BuildInfo>.Transfer(ref DatTransfer t, BuildInfo? value)
    {
        var b = value ?? new BuildInfo(default(Unread));
        b.ModelId = t.U32(b.ModelId, "building model id");
        b.Frame = t.Frame(b.Frame, "building frame");
        b.NumLeaves = t.U32(b.NumLeaves, "building NumLeaves");
        int n = t.Count32(b.Portals?.Count ?? 0, BuildingPortal.MinSize, "building portal count");
        b.Portals = t.List(b.Portals, n);
        return b;
    }
}
