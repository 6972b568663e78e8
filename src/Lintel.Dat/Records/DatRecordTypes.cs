using Lintel.Dat.Container;

namespace Lintel.Dat.Records;

/// <summary>What kind of record an id names in a given dat.</summary>
public enum DatRecordType
{
    Unknown,
    Iteration,
    LandBlock,
    LandBlockInfo,
    EnvCell,
    GfxObj,
    Setup,
    Animation,
    Palette,
    SurfaceTexture,
    RenderSurface,
    Surface,
    MotionTable,
    Wave,
    Environment,
    PaletteSet,
    Clothing,
    GfxObjDegradeInfo,
    Scene,
    Region,
    RenderTexture,
    SoundTable,
    ParticleEmitter,
    PhysicsScript,
    PhysicsScriptTable,
}

/// <summary>Classifies ids by dat kind and id range, and parses the record types Lintel understands.</summary>
public static class DatRecordTypes
{
    /// <summary>The record type an id has in a dat of the given kind.</summary>
    public static DatRecordType Classify(DatKind kind, uint id)
    {
        if (id == DatIteration.RecordId) return DatRecordType.Iteration;
        if (kind == DatKind.Cell)
        {
            return (id & 0xFFFF) switch
            {
                0xFFFF => DatRecordType.LandBlock,
                0xFFFE => DatRecordType.LandBlockInfo,
                >= 0x0100 => DatRecordType.EnvCell,
                _ => DatRecordType.Unknown,
            };
        }
        if (kind != DatKind.Portal) return DatRecordType.Unknown;
        return (id >> 24) switch
        {
            0x01 => DatRecordType.GfxObj,
            0x02 => DatRecordType.Setup,
            0x03 => DatRecordType.Animation,
            0x04 => DatRecordType.Palette,
            0x05 => DatRecordType.SurfaceTexture,
            0x06 or 0x07 => DatRecordType.RenderSurface,
            0x08 => DatRecordType.Surface,
            0x09 => DatRecordType.MotionTable,
            0x0A => DatRecordType.Wave,
            0x0D => DatRecordType.Environment,
            0x0F => DatRecordType.PaletteSet,
            0x10 => DatRecordType.Clothing,
            0x11 => DatRecordType.GfxObjDegradeInfo,
            0x12 => DatRecordType.Scene,
            0x13 => DatRecordType.Region,
            0x15 => DatRecordType.RenderTexture,
            0x20 => DatRecordType.SoundTable,
            0x32 => DatRecordType.ParticleEmitter,
            0x33 => DatRecordType.PhysicsScript,
            0x34 => DatRecordType.PhysicsScriptTable,
            _ => DatRecordType.Unknown,
        };
    }

    /// <summary>True when Lintel has a typed reader for this record type.</summary>
    public static bool IsTyped(DatRecordType type) => type is DatRecordType.Iteration or DatRecordType.LandBlock
        or DatRecordType.LandBlockInfo or DatRecordType.EnvCell or DatRecordType.GfxObj or DatRecordType.Setup
        or DatRecordType.Palette or DatRecordType.SurfaceTexture or DatRecordType.RenderSurface or DatRecordType.Surface
        or DatRecordType.Environment or DatRecordType.Scene or DatRecordType.Region or DatRecordType.RenderTexture;

    /// <summary>Parses a payload as its typed record, or returns null for types Lintel keeps as raw bytes.</summary>
    public static IDatRecord? Parse(DatRecordType type, ReadOnlySpan<byte> payload, uint id) => type switch
    {
        DatRecordType.Iteration => DatRecord.Parse<DatIteration>(payload, id),
        DatRecordType.LandBlock => DatRecord.Parse<LandBlock>(payload, id),
        DatRecordType.LandBlockInfo => DatRecord.Parse<LandBlockInfo>(payload, id),
        DatRecordType.EnvCell => DatRecord.Parse<EnvCell>(payload, id),
        DatRecordType.GfxObj => DatRecord.Parse<GfxObj>(payload, id),
        DatRecordType.Setup => DatRecord.Parse<Setup>(payload, id),
        DatRecordType.Palette => DatRecord.Parse<Palette>(payload, id),
        DatRecordType.SurfaceTexture or DatRecordType.RenderTexture => DatRecord.Parse<SurfaceTexture>(payload, id),
        DatRecordType.RenderSurface => DatRecord.Parse<RenderSurface>(payload, id),
        DatRecordType.Surface => DatRecord.Parse<Surface>(payload, id),
        DatRecordType.Environment => DatRecord.Parse<EnvironmentRecord>(payload, id),
        DatRecordType.Scene => DatRecord.Parse<Scene>(payload, id),
        DatRecordType.Region => DatRecord.Parse<Region>(payload, id),
        _ => null,
    };

    /// <summary>Reads and parses an entry of a dat, with file context on errors; null for untyped records.</summary>
    public static IDatRecord? Read(DatFile dat, uint id)
    {
        ArgumentNullException.ThrowIfNull(dat);
        return Read(dat, dat.GetEntry(id));
    }

    /// <summary>
    /// Parses the entry's payload as its typed record (no directory lookup), from the mapped bytes or a pooled buffer,
    /// never a copy of its own; null for untyped records.
    /// </summary>
    public static IDatRecord? Read(DatFile dat, DatEntry entry)
    {
        ArgumentNullException.ThrowIfNull(dat);
        var type = Classify(dat.Kind, entry.Id);
        if (!IsTyped(type)) return null;
        return dat.ReadPayload(entry, (dat, type), static (payload, state, in entry) =>
        {
            try
            {
                return Parse(state.type, payload, entry.Id);
            }
            catch (DatFormatException ex)
            {
                throw state.dat.InContext(ex, entry);
            }
        });
    }

    /// <summary>
    /// Parses the entry as its typed record through <see cref="DatFile.ParseRecord{T}(in DatEntry)"/>, the call a reader
    /// that knows the record's type makes (one generic instance per type, against <see cref="Read(DatFile, DatEntry)"/>'s
    /// one dispatch over the payload); null for untyped records. What `lintel bench dat` and the benchmarks time as the
    /// typed read.
    /// </summary>
    public static IDatRecord? ReadTyped(DatFile dat, in DatEntry entry)
    {
        ArgumentNullException.ThrowIfNull(dat);
        return Classify(dat.Kind, entry.Id) switch
        {
            DatRecordType.Iteration => dat.ParseRecord<DatIteration>(entry),
            DatRecordType.LandBlock => dat.ParseRecord<LandBlock>(entry),
            DatRecordType.LandBlockInfo => dat.ParseRecord<LandBlockInfo>(entry),
            DatRecordType.EnvCell => dat.ParseRecord<EnvCell>(entry),
            DatRecordType.GfxObj => dat.ParseRecord<GfxObj>(entry),
            DatRecordType.Setup => dat.ParseRecord<Setup>(entry),
            DatRecordType.Palette => dat.ParseRecord<Palette>(entry),
            DatRecordType.SurfaceTexture or DatRecordType.RenderTexture => dat.ParseRecord<SurfaceTexture>(entry),
            DatRecordType.RenderSurface => dat.ParseRecord<RenderSurface>(entry),
            DatRecordType.Surface => dat.ParseRecord<Surface>(entry),
            DatRecordType.Environment => dat.ParseRecord<EnvironmentRecord>(entry),
            DatRecordType.Scene => dat.ParseRecord<Scene>(entry),
            DatRecordType.Region => dat.ParseRecord<Region>(entry),
            _ => null,
        };
    }

    /// <summary>Parses a record type name ("GfxObj", "envcell", case-insensitive).</summary>
    public static bool TryParseName(string name, out DatRecordType type) =>
        Enum.TryParse(name, ignoreCase: true, out type) && Enum.IsDefined(type);

}
