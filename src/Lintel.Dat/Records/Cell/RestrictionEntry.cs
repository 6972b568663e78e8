using Lintel.Dat.IO;

namespace Lintel.Dat.Records;

/// <summary>
/// One (u32 key, u32 value) pair of a <see cref="LandBlockInfo"/> restriction table. The value is a
/// restriction/owner object id (e.g. 0x7526200C); ACE calls the key "Landblock" (the restricted
/// landblock), which neither reader confirms. Both are kept raw.
/// </summary>
public sealed class RestrictionEntry : IDatTransferable<RestrictionEntry>
{
    /// <summary>Serialised size.</summary>
    public const int Size = 8;

    public RestrictionEntry() { }

    public RestrictionEntry(uint key, uint value)
    {
        Key = key;
        Value = value;
    }

    public uint Key { get; set; }
    public uint Value { get; set; }

    /// <summary>The layout: u32 key, u32 value.</summary>
    static RestrictionEntry IDatTransferable<RestrictionEntry>.Transfer(ref DatTransfer t, RestrictionEntry? value)
    {
        var e = value ?? new RestrictionEntry();
        e.Key = t.U32(e.Key, "restriction key");
        e.Value = t.U32(e.Value, "restriction value");
        return e;
    }
}
