namespace Lintel.Dat.Records;

/// <summary>
/// Raw u16 flags of a <see cref="CellPortal"/> or <see cref="BuildingPortal"/>. Undocumented bits (e.g. 0x4,
/// seen in retail cell 0xA9B40170 with flags 5) are kept as-is.
/// </summary>
[Flags]
public enum PortalFlags : ushort
{
    None = 0,

    /// <summary>Bit 0: exact match.</summary>
    ExactMatch = 0x0001,

    /// <summary>
    /// Bit 1, the raw bit both DRW and ACE name "PortalSide". Trap: the client's <c>portal_side</c> boolean is
    /// the NEGATION of this bit (true iff it is clear); use the <c>PortalSide</c> properties for that meaning.
    /// </summary>
    PortalSideBit = 0x0002,
}

/// <summary>Raw u32 flags of an <see cref="EnvCell"/>; unknown bits (e.g. 0x4) are kept as-is.</summary>
[Flags]
public enum EnvCellFlags : uint
{
    None = 0,

    /// <summary>The cell can see the outdoors (client <c>seen_outside</c>).</summary>
    SeenOutside = 0x1,

    /// <summary>A static-object list follows the visible-cell list.</summary>
    HasStaticObjs = 0x2,

    /// <summary>A u32 restriction object id ends the record.</summary>
    HasRestrictionObj = 0x8,
}

/// <summary>
/// The one place that knows how the portal flag bits read: shared by <see cref="CellPortal"/> and
/// <see cref="BuildingPortal"/>. The client's <c>portal_side</c> is the NEGATION of raw bit 0x2.
/// </summary>
public static class PortalFlagBits
{
    public static bool IsExactMatch(this PortalFlags flags) => (flags & PortalFlags.ExactMatch) != 0;

    public static PortalFlags WithExactMatch(this PortalFlags flags, bool value) =>
        value ? flags | PortalFlags.ExactMatch : flags & ~PortalFlags.ExactMatch;

    /// <summary>The client's <c>portal_side</c>: true iff raw bit 0x2 is clear.</summary>
    public static bool ClientPortalSide(this PortalFlags flags) => (flags & PortalFlags.PortalSideBit) == 0;

    public static PortalFlags WithClientPortalSide(this PortalFlags flags, bool value) =>
        value ? flags & ~PortalFlags.PortalSideBit : flags | PortalFlags.PortalSideBit;
}
