using System.Collections;
using System.Numerics;
using System.Reflection;
using System.Text;
using Lintel.Dat.Records;

namespace Lintel.Dat.Tests;

/// <summary>
/// Random records for the equality test: every data field of every record type (every auto-property, found by
/// reflection, of the record and of everything it holds) gets a seeded random non-default value, within the field's
/// domain — the flags that gate optional parts and the optional parts agree, counts that size other lists size
/// them, a BSP node holds what its tree kind stores. Fields are found by reflection, so a field added to a record is
/// filled without touching this class (<see cref="RecordEqualityTests"/> fails if one is ever left default).
/// </summary>
internal sealed class RecordGenerator
{
    private readonly Random _rng;

    public RecordGenerator(int seed) => _rng = new Random(seed);

    /// <summary>The concrete record types a dat stores (the roots of everything else).</summary>
    public static IReadOnlyList<Type> RecordTypes { get; } =
        [.. typeof(IDatRecord).Assembly.GetTypes().Where(t => typeof(IDatRecord).IsAssignableFrom(t) && !t.IsAbstract && !t.IsInterface).OrderBy(t => t.Name)];

    /// <summary>A random instance of record type <paramref name="type"/>.</summary>
    public IDatRecord Record(Type type) => (IDatRecord)Fill(type, 0);

    // ---- generic filling ----

    private object Fill(Type type, int depth)
    {
        if (type.IsAbstract) type = Pick(ConcreteSubtypes(type));
        if (type == typeof(BspNode)) return Bsp(Pick([BspTreeKind.Cell, BspTreeKind.Physics, BspTreeKind.Drawing]), 1);
        object o = Activator.CreateInstance(type)!;
        foreach (var field in DataFields(type))
            field.SetValue(o, Value(field.FieldType, depth + 1));
        Fix(o);
        return o;
    }

    private object? Value(Type type, int depth)
    {
        if (Nullable.GetUnderlyingType(type) is { } inner) return Value(inner, depth);
        if (type.IsEnum) return Enum.ToObject(type, Value(Enum.GetUnderlyingType(type), depth)!);
        if (type == typeof(byte)) return (byte)_rng.Next(1, 256);
        if (type == typeof(sbyte)) return (sbyte)_rng.Next(1, 128);
        if (type == typeof(ushort)) return (ushort)_rng.Next(1, 65536);
        if (type == typeof(short)) return (short)_rng.Next(1, 32768);
        if (type == typeof(uint)) return (uint)_rng.NextInt64(1, 1L << 32);
        if (type == typeof(int)) return _rng.Next(1, int.MaxValue);
        if (type == typeof(ulong)) return (ulong)_rng.NextInt64(1, long.MaxValue);
        if (type == typeof(float)) return Float();
        if (type == typeof(double)) return (_rng.NextDouble() - 0.5) * Math.Pow(10, _rng.Next(-3, 9)) + 1e-9;
        if (type == typeof(bool)) return true;
        if (type == typeof(string)) return Text();
        if (type == typeof(Vector2)) return new Vector2(Float(), Float());
        if (type == typeof(Vector3)) return new Vector3(Float(), Float(), Float());
        if (type == typeof(Quaternion)) return new Quaternion(Float(), Float(), Float(), Float());
        if (type.IsArray)
        {
            var element = type.GetElementType()!;
            var array = Array.CreateInstance(element, _rng.Next(1, 9));
            for (int i = 0; i < array.Length; i++) array.SetValue(Value(element, depth), i);
            return array;
        }
        if (type.IsGenericType && type.GetGenericTypeDefinition() == typeof(List<>))
        {
            var element = type.GetGenericArguments()[0];
            var list = (IList)Activator.CreateInstance(type)!;
            // Deep structures get short lists: every level still holds something.
            int n = depth > 6 ? 1 : _rng.Next(1, 4);
            for (int i = 0; i < n; i++) list.Add(Value(element, depth));
            return list;
        }
        if (type.Assembly == typeof(IDatRecord).Assembly) return Fill(type, depth);
        throw new NotSupportedException($"the generator has no values for {type}");
    }

    private float Float()
    {
        // Any finite non-zero float, small and large, with full mantissas (a field swapped with another differs).
        float v = (float)((_rng.NextDouble() - 0.5) * Math.Pow(10, _rng.Next(-4, 7)));
        return v == 0 ? 1.5f : v;
    }

    private string Text()
    {
        var sb = new StringBuilder();
        int n = _rng.Next(1, 13);
        for (int i = 0; i < n; i++) sb.Append((char)_rng.Next(0x20, 0x100)); // Latin-1, as the dat stores it
        return sb.ToString();
    }

    private T Pick<T>(IReadOnlyList<T> items) => items[_rng.Next(items.Count)];

    private bool Chance(int percent) => _rng.Next(100) < percent;

    /// <summary>The instance fields behind a type's auto-properties (its data), base types included.</summary>
    public static IEnumerable<FieldInfo> DataFields(Type type)
    {
        for (var t = type; t != null && t != typeof(object) && t != typeof(ValueType); t = t.BaseType)
        {
            foreach (var f in t.GetFields(BindingFlags.Instance | BindingFlags.NonPublic | BindingFlags.Public | BindingFlags.DeclaredOnly))
                if (f.Name.EndsWith(">k__BackingField", StringComparison.Ordinal) || f.IsPublic) yield return f;
        }
    }

    /// <summary>The property a data field stands for.</summary>
    public static string MemberName(FieldInfo f) => f.Name.StartsWith('<') ? f.Name[1..f.Name.IndexOf('>', StringComparison.Ordinal)] : f.Name;

    public static IReadOnlyList<Type> ConcreteSubtypes(Type type) =>
        [.. type.Assembly.GetTypes().Where(t => type.IsAssignableFrom(t) && !t.IsAbstract).OrderBy(t => t.Name)];

    // ---- the domains ----

    private void Fix(object o)
    {
        switch (o)
        {
            case EnvCell c:
                c.RepeatedId = Chance(50) ? null : c.Id ^ (uint)_rng.Next(1, int.MaxValue);
                c.HasStaticObjs = Chance(75);
                c.HasRestrictionObj = Chance(75);
                if (!c.HasStaticObjs) c.StaticObjects = [];
                if (!c.HasRestrictionObj) c.RestrictionObj = 0;
                break;
            case LandBlock b:
                b.Terrain = [.. Enumerable.Range(0, LandBlock.VertexCount).Select(_ => (ushort)_rng.Next(1, 65536))];
                b.Height = [.. Enumerable.Range(0, LandBlock.VertexCount).Select(_ => (byte)_rng.Next(1, 256))];
                break;
            case LandBlockInfo i:
                i.HasRestrictionTable = Chance(75);
                if (!i.HasRestrictionTable)
                {
                    i.Restrictions = [];
                    i.RestrictionBucketCount = LandBlockInfo.DefaultRestrictionBucketCount; // not stored without the table
                }
                break;
            case Surface s:
                s.TypeFlags = Chance(50) ? s.TypeFlags | Surface.TextureFlagsMask : s.TypeFlags & ~Surface.TextureFlagsMask;
                if (s.HasTexture) s.Color = default;
                else s.OrigTextureId = s.OrigPaletteId = 0;
                break;
            case RenderSurface r:
                if (Chance(50)) r.Format = Pick([PixelFormat.P8, PixelFormat.Index16]);
                if (!RenderSurface.StoresPaletteId(r.Format)) r.DefaultPaletteId = null;
                break;
            case GfxObj g:
                g.Flags = (g.Flags & ~(GfxObj.FlagHasPhysics | GfxObj.FlagHasDrawing | GfxObj.FlagHasDidDegrade))
                    | (Chance(75) ? GfxObj.FlagHasPhysics : 0) | (Chance(75) ? GfxObj.FlagHasDrawing : 0) | (Chance(75) ? GfxObj.FlagHasDidDegrade : 0);
                if ((g.Flags & GfxObj.FlagHasPhysics) != 0) g.PhysicsBsp = Bsp(BspTreeKind.Physics, 1);
                else (g.PhysicsBsp, g.PhysicsPolygons) = (null, []);
                if ((g.Flags & GfxObj.FlagHasDrawing) != 0) g.DrawingBsp = Bsp(BspTreeKind.Drawing, 1);
                else (g.DrawingBsp, g.Polygons) = (null, []);
                if ((g.Flags & GfxObj.FlagHasDidDegrade) == 0) g.DidDegrade = 0;
                break;
            case CellStruct c:
                c.CellBsp = Bsp(BspTreeKind.Cell, 1);
                c.PhysicsBsp = Bsp(BspTreeKind.Physics, 1);
                if (Chance(75)) c.DrawingBsp = Bsp(BspTreeKind.Drawing, 1);
                else (c.DrawingBsp, c.DrawingBspFlag) = (null, 0);
                break;
            case Polygon:
                // A value: fix the boxed one in place (a pattern variable would be a copy).
                ref var poly = ref System.Runtime.CompilerServices.Unsafe.Unbox<Polygon>(o);
                if (Chance(50)) poly.SidesType = Polygon.SidesClockwise;
                if (Chance(25)) poly.Stippling = (byte)(poly.Stippling & ~(Polygon.StipplingNoPos | Polygon.StipplingNoNeg));
                poly.PosUVIndices = poly.HasPosUVIndices ? UVs(poly.VertexIds.Length) : [];
                poly.NegUVIndices = poly.HasNegUVIndices ? UVs(poly.VertexIds.Length) : [];
                break;
            case Setup s:
                s.Flags = (SetupFlags)((uint)s.Flags & ~3u) | (Chance(75) ? SetupFlags.HasParent : 0) | (Chance(75) ? SetupFlags.HasDefaultScale : 0);
                int parts = s.Parts.Count;
                s.ParentIndices = (s.Flags & SetupFlags.HasParent) != 0 ? [.. Enumerable.Range(0, parts).Select(_ => (uint)Value(typeof(uint), 9)!)] : [];
                s.DefaultScales = (s.Flags & SetupFlags.HasDefaultScale) != 0 ? [.. Enumerable.Range(0, parts).Select(_ => (Vector3)Value(typeof(Vector3), 9)!)] : [];
                foreach (var p in s.PlacementFrames)
                    p.AnimationFrame.Frames = [.. Enumerable.Range(0, parts).Select(_ => (Frame)Value(typeof(Frame), 9)!)];
                break;
            case ReplaceObjectHook h:
                uint offset = Chance(50) ? (uint)_rng.Next(0, 0x8000) : (uint)_rng.Next(0x8000, 0x40000000);
                h.GfxObjId = ReplaceObjectHook.GfxObjBase + offset;
                h.LongForm = offset > 0x7FFF || Chance(50);
                h.LongFormBit14 = h.LongForm && Chance(50);
                break;
            case Region r:
                r.PartsMask = (RegionParts)((uint)r.PartsMask & ~(uint)(RegionParts.HasSkyInfo | RegionParts.HasSoundInfo | RegionParts.HasSceneInfo | RegionParts.HasRegionMisc))
                    | (Chance(75) ? RegionParts.HasSkyInfo : 0) | (Chance(75) ? RegionParts.HasSoundInfo : 0)
                    | (Chance(75) ? RegionParts.HasSceneInfo : 0) | (Chance(75) ? RegionParts.HasRegionMisc : 0);
                if ((r.PartsMask & RegionParts.HasSkyInfo) == 0) r.Sky = null;
                if ((r.PartsMask & RegionParts.HasSoundInfo) == 0) r.Sound = null;
                if ((r.PartsMask & RegionParts.HasSceneInfo) == 0) r.Scene = null;
                if ((r.PartsMask & RegionParts.HasRegionMisc) == 0) r.Misc = null;
                break;
            case Lintel.Dat.Records.LandDefs d:
                d.LandHeightTable = [.. Enumerable.Range(0, Lintel.Dat.Records.LandDefs.HeightTableLength).Select(_ => Float())];
                break;
            case DatIteration it:
                // N, then negative counts that bring it to 0 or below only at the last pair.
                it.Current = _rng.Next(1, 1000);
                int left = it.Current;
                it.Ranges = [];
                while (left > 0)
                {
                    int count = Chance(50) ? left : _rng.Next(1, left + 1);
                    if (Chance(10)) count = left + _rng.Next(1, 5); // past zero: the read stops there too
                    it.Ranges.Add(new IterationRange(-count, _rng.Next(1, int.MaxValue)));
                    left -= count;
                }
                break;
        }
    }

    private byte[] UVs(int n) => [.. Enumerable.Range(0, n).Select(_ => (byte)_rng.Next(1, 256))];

    /// <summary>A BSP (sub)tree of the given kind, with exactly the fields that kind stores set and the rest default.</summary>
    private BspNode Bsp(BspTreeKind kind, int depth)
    {
        uint[] inner = [BspTag.BPnn, BspTag.BPIn, BspTag.BpIN, BspTag.BpnN, BspTag.BPIN, BspTag.BPnN, BspTag.PORT];
        uint tag = depth >= 4 || Chance(30) ? BspTag.LEAF : Pick(inner);
        if (Chance(5) && depth < 4) tag = Pick([BspTag.BPOL, BspTag.BPFL]); // known tags without children
        var node = new BspNode { Tag = tag };
        if (tag == BspTag.LEAF)
        {
            node.LeafIndex = _rng.Next(1, int.MaxValue);
            if (kind == BspTreeKind.Physics)
            {
                node.Solid = _rng.Next(1, int.MaxValue);
                node.BoundingSphere = (DatSphere)Value(typeof(DatSphere), 9)!;
                node.PolygonIds = (ushort[])Value(typeof(ushort[]), 1)!;
            }
            return node;
        }
        node.SplittingPlane = (DatPlane)Value(typeof(DatPlane), 9)!;
        if (BspTag.HasPositiveChild(tag)) node.PositiveChild = Bsp(kind, depth + 1);
        if (BspTag.HasNegativeChild(tag)) node.NegativeChild = Bsp(kind, depth + 1);
        if (kind == BspTreeKind.Cell) return node;
        if (tag == BspTag.PORT)
        {
            if (kind == BspTreeKind.Drawing)
            {
                node.BoundingSphere = (DatSphere)Value(typeof(DatSphere), 9)!;
                node.PolygonIds = (ushort[])Value(typeof(ushort[]), 1)!;
                node.Portals = (BspPortalRef[])Value(typeof(BspPortalRef[]), 1)!;
            }
            return node;
        }
        node.BoundingSphere = (DatSphere)Value(typeof(DatSphere), 9)!;
        if (kind == BspTreeKind.Drawing) node.PolygonIds = (ushort[])Value(typeof(ushort[]), 1)!;
        return node;
    }
}

/// <summary>Field-by-field equality of two records, floats bit for bit, naming the first path where they differ.</summary>
internal static class RecordComparer
{
    public static string? FirstDifference(object? expected, object? actual, string path = "")
    {
        if (expected is null || actual is null)
            return expected is null && actual is null ? null : $"{path}: {Show(expected)} written, {Show(actual)} read";
        var type = expected.GetType();
        if (type != actual.GetType()) return $"{path}: a {type.Name} written, a {actual.GetType().Name} read";
        switch (expected)
        {
            case float f:
                return BitConverter.SingleToInt32Bits(f) == BitConverter.SingleToInt32Bits((float)actual) ? null : $"{path}: {f:R} written, {actual:R} read";
            case double d:
                return BitConverter.DoubleToInt64Bits(d) == BitConverter.DoubleToInt64Bits((double)actual) ? null : $"{path}: {d:R} written, {actual:R} read";
            case Vector2 or Vector3 or Quaternion:
                return FloatsOf(expected).SequenceEqual(FloatsOf(actual)) ? null : $"{path}: {expected} written, {actual} read";
            case string or Enum or bool or byte or sbyte or short or ushort or int or uint or long or ulong:
                return expected.Equals(actual) ? null : $"{path}: {expected} written, {actual} read";
            case IList a:
                var b = (IList)actual;
                if (a.Count != b.Count) return $"{path}: {a.Count} entries written, {b.Count} read";
                for (int i = 0; i < a.Count; i++)
                    if (FirstDifference(a[i], b[i], $"{path}[{i}]") is { } d) return d;
                return null;
        }
        foreach (var field in RecordGenerator.DataFields(type))
        {
            string name = $"{path}{(path.Length == 0 ? type.Name : "")}.{RecordGenerator.MemberName(field)}";
            // What a user reads: through the property where there is one (a list a record makes only when asked for it,
            // EnvCell.StaticObjects, is null behind a cell read without one and empty to everyone who looks).
            var property = field.DeclaringType!.GetProperty(RecordGenerator.MemberName(field), BindingFlags.Instance | BindingFlags.Public | BindingFlags.DeclaredOnly);
            object? Read(object record) => property?.GetMethod is { IsPublic: true } ? property.GetValue(record) : field.GetValue(record);
            if (FirstDifference(Read(expected), Read(actual), name) is { } d) return d;
        }
        return null;
    }

    private static string Show(object? o) => o is null ? "null" : o.ToString() ?? "?";

    private static IEnumerable<int> FloatsOf(object v) => v switch
    {
        Vector2 a => [BitConverter.SingleToInt32Bits(a.X), BitConverter.SingleToInt32Bits(a.Y)],
        Vector3 a => [BitConverter.SingleToInt32Bits(a.X), BitConverter.SingleToInt32Bits(a.Y), BitConverter.SingleToInt32Bits(a.Z)],
        Quaternion q => [BitConverter.SingleToInt32Bits(q.X), BitConverter.SingleToInt32Bits(q.Y), BitConverter.SingleToInt32Bits(q.Z), BitConverter.SingleToInt32Bits(q.W)],
        _ => [],
    };
}
