using System.Numerics;
using Lintel.Physics;
using Lintel.World;

namespace Lintel.Cluster;

/// <summary>A body as a region owns it: its global id (its place in body order), its walk's heading, the regions that mirror it, and its physics state.</summary>
internal sealed record OwnedBody(int Id, float Heading, int[] MirroredBy, BodySnapshot Snapshot);

/// <summary>A body as a neighbour sees it: its id and physics state.</summary>
internal readonly record struct MirroredBody(int Id, BodySnapshot Snapshot);

/// <summary>
/// Bodies as bytes, for messages between regions and for checkpoints: every number written with its exact bits
/// (little-endian), so a body decoded on another machine is the body that was encoded. One format, independent of
/// the serializer Orleans or a storage provider is set up with.
/// </summary>
internal static class BodyCodec
{
    private const byte Version = 1;

    public static byte[] EncodeOwned(IReadOnlyList<OwnedBody> bodies)
    {
        using var stream = new MemoryStream();
        using var w = new BinaryWriter(stream);
        w.Write(Version);
        w.Write(bodies.Count);
        foreach (var b in bodies)
        {
            w.Write(b.Id);
            w.Write(b.Heading);
            w.Write((byte)b.MirroredBy.Length);
            foreach (int r in b.MirroredBy) w.Write(r);
            Write(w, b.Snapshot);
        }
        w.Flush();
        return stream.ToArray();
    }

    public static List<OwnedBody> DecodeOwned(byte[] bytes)
    {
        using var r = Reader(bytes);
        int n = Count(r);
        var bodies = new List<OwnedBody>(n);
        for (int i = 0; i < n; i++)
        {
            int id = r.ReadInt32();
            float heading = r.ReadSingle();
            var mirroredBy = new int[r.ReadByte()];
            for (int k = 0; k < mirroredBy.Length; k++) mirroredBy[k] = r.ReadInt32();
            bodies.Add(new OwnedBody(id, heading, mirroredBy, Read(r)));
        }
        return bodies;
    }

    public static byte[] EncodeMirrored(IReadOnlyList<MirroredBody> bodies)
    {
        using var stream = new MemoryStream();
        using var w = new BinaryWriter(stream);
        w.Write(Version);
        w.Write(bodies.Count);
        foreach (var b in bodies)
        {
            w.Write(b.Id);
            Write(w, b.Snapshot);
        }
        w.Flush();
        return stream.ToArray();
    }

    public static List<MirroredBody> DecodeMirrored(byte[] bytes)
    {
        using var r = Reader(bytes);
        int n = Count(r);
        var bodies = new List<MirroredBody>(n);
        for (int i = 0; i < n; i++) bodies.Add(new MirroredBody(r.ReadInt32(), Read(r)));
        return bodies;
    }

    private static BinaryReader Reader(byte[] bytes)
    {
        ArgumentNullException.ThrowIfNull(bytes);
        var r = new BinaryReader(new MemoryStream(bytes, writable: false));
        try
        {
            byte version = r.ReadByte();
            if (version != Version) throw new InvalidDataException($"bodies encoded in format {version}; this build reads format {Version}");
        }
        catch (EndOfStreamException)
        {
            throw new InvalidDataException("an empty body message");
        }
        return r;
    }

    private static int Count(BinaryReader r)
    {
        int n = r.ReadInt32();
        if (n < 0 || n > (r.BaseStream.Length - r.BaseStream.Position) / 8) throw new InvalidDataException($"a body message claims {n} bodies in {r.BaseStream.Length} bytes");
        return n;
    }

    private static void Write(BinaryWriter w, BodySnapshot s)
    {
        w.Write(s.Position.Cell.Value);
        Write(w, s.Position.Frame.Origin);
        var q = s.Position.Frame.Orientation;
        w.Write(q.X);
        w.Write(q.Y);
        w.Write(q.Z);
        w.Write(q.W);
        Write(w, s.Velocity);
        w.Write((uint)s.State);
        w.Write((int)s.Kind);
        w.Write(s.Friction);
        w.Write(s.Elasticity);
        var c = s.Contact;
        int flags = (c.InContact ? 1 : 0) | (c.OnWalkable ? 2 : 0) | (c.IsWater ? 4 : 0) | (s.ContactOnShape ? 8 : 0)
            | (s.SlidingNormal.HasValue ? 16 : 0) | (s.LastCollisionNormal.HasValue ? 32 : 0);
        w.Write((byte)flags);
        Write(w, c.Plane.Normal);
        w.Write(c.Plane.D);
        w.Write(c.PlaneCell.Value);
        if (s.SlidingNormal is { } sliding) Write(w, sliding);
        if (s.LastCollisionNormal is { } hit) Write(w, hit);
        w.Write(s.FramesStationaryFall);
        w.Write(s.PendingTime);
        w.Write(s.TransitionCount);
        w.Write(s.ShadowOrder);
        w.Write((byte)s.ShadowCells.Count);
        foreach (var cell in s.ShadowCells) w.Write(cell.Value);
    }

    private static BodySnapshot Read(BinaryReader r)
    {
        var cell = new CellId(r.ReadUInt32());
        var origin = ReadVector(r);
        var q = new Quaternion(r.ReadSingle(), r.ReadSingle(), r.ReadSingle(), r.ReadSingle());
        var velocity = ReadVector(r);
        var state = (PhysicsState)r.ReadUInt32();
        var kind = (ObjectKind)r.ReadInt32();
        float friction = r.ReadSingle(), elasticity = r.ReadSingle();
        int flags = r.ReadByte();
        var normal = ReadVector(r);
        float d = r.ReadSingle();
        var planeCell = new CellId(r.ReadUInt32());
        Vector3? sliding = (flags & 16) != 0 ? ReadVector(r) : null;
        Vector3? hit = (flags & 32) != 0 ? ReadVector(r) : null;
        int stationary = r.ReadInt32();
        double pending = r.ReadDouble();
        long transitions = r.ReadInt64(), order = r.ReadInt64();
        var shadows = new CellId[r.ReadByte()];
        for (int i = 0; i < shadows.Length; i++) shadows[i] = new CellId(r.ReadUInt32());
        var contact = new BodyContact((flags & 1) != 0, (flags & 2) != 0, new Lintel.World.Plane(normal, d), planeCell, (flags & 4) != 0);
        return new BodySnapshot(new Position(cell, new AFrame(origin, q)), velocity, state, kind, friction, elasticity, contact, (flags & 8) != 0,
            sliding, stationary, hit, pending, transitions, order, shadows);
    }

    private static void Write(BinaryWriter w, Vector3 v)
    {
        w.Write(v.X);
        w.Write(v.Y);
        w.Write(v.Z);
    }

    private static Vector3 ReadVector(BinaryReader r) => new(r.ReadSingle(), r.ReadSingle(), r.ReadSingle());
}
