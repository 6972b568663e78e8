using Lintel.Dat.Records;

namespace Lintel.World.Cells;

/// <summary>How a Setup's parts stand when the object is at rest, shared by collision and drawing.</summary>
public static class SetupRest
{
    /// <summary>Retail's resting placement key (<c>SetPlacementFrame(0x65)</c>); 0 is the default placement.</summary>
    public const uint RestingPlacement = 0x65;

    /// <summary>
    /// Part <paramref name="k"/> of a Setup at rest: its frame in the resting placement (else the default
    /// placement 0; identity if neither) and its default scale (applied, as retail, only when every part has one).
    /// A non-finite or zero-length frame, or a scale that is not positive and finite, is a <see cref="WorldDataException"/>.
    /// </summary>
    public static (AFrame Frame, float Scale) Part(Setup setup, int k, string owner)
    {
        var placement = setup.PlacementFrames.Find(p => p.Placement == RestingPlacement) ?? setup.PlacementFrames.Find(p => p.Placement == 0);
        var frame = placement != null && k < placement.AnimationFrame.Frames.Count ? AFrame.FromDat(placement.AnimationFrame.Frames[k]) : AFrame.Identity;
        if (!IsUsable(frame)) throw new WorldDataException($"{owner} Setup 0x{setup.Id:X8} part {k} has a non-finite placement frame");
        float scale = setup.DefaultScales.Count == setup.Parts.Count ? setup.DefaultScales[k].Z : 1;
        if (!(scale > 0) || !float.IsFinite(scale)) throw new WorldDataException($"{owner} Setup 0x{setup.Id:X8} part {k} has scale {scale}");
        return (frame with { Orientation = System.Numerics.Quaternion.Normalize(frame.Orientation) }, scale);
    }

    /// <summary>A usable frame: finite, with a rotation that can be normalised (not the zero quaternion).</summary>
    public static bool IsUsable(AFrame f) =>
        float.IsFinite(f.Origin.X + f.Origin.Y + f.Origin.Z) && float.IsFinite(f.Orientation.X + f.Orientation.Y + f.Orientation.Z + f.Orientation.W)
        && f.Orientation.LengthSquared() > 1e-6f;
}
