using System.Numerics;
using System.Runtime.CompilerServices;
using Lintel.World;
using Lintel.World.Bsp;
using Lintel.World.Cells;

namespace Lintel.Physics;

/// <summary>Retail <c>SPHEREPATH::InsertType</c>.</summary>
internal enum InsertType : byte
{
    Transition = 0,
    Placement = 1,
    InitialPlacement = 2,
}

/// <summary>
/// Retail <c>SPHEREPATH</c>: the sweep state. <see cref="CurCell"/> / <see cref="CurPos"/> are the accepted
/// membership latch; <see cref="CheckCell"/> / <see cref="CheckPos"/> the candidate of the current sub-step.
/// Positions are landblock-local to their own cell id; sphere centres are cached in the candidate's
/// (GlobalSphere) or current position's (GlobalCurrCenter) landblock frame.
/// </summary>
internal sealed class SpherePath
{
    public int NumSphere;
    public Two<Sphere> LocalSphere;
    public Vector3 LocalLowPoint;
    public Two<Sphere> GlobalSphere;
    public Vector3 GlobalLowPoint;
    public Two<Vector3> GlobalCurrCenter;

    // The spheres re-expressed in the frame of the cell or part being tested.
    public Two<Sphere> LocalSpaceSphere;
    public Two<Vector3> LocalSpaceCurrCenter;
    public AFrame LocalSpaceFrame;

    /// <summary>The cell whose landblock <see cref="LocalSpaceFrame"/> is expressed in.</summary>
    public CellId LocalSpaceCell;
    public Vector3 LocalSpaceZ;

    public ObjCell? BeginCell;
    public Position BeginPos;
    public bool HasBeginPos;
    public Position EndPos;

    public ObjCell? CurCell;
    public Position CurPos;
    public ObjCell? CheckCell;
    public Position CheckPos;
    public Vector3 GlobalOffset;
    public InsertType InsertType;
    public InsertType Backup;
    public ObjCell? BackupCell;
    public Position BackupCheckPos;

    public bool StepUp;
    public Vector3 StepUpNormal;
    public bool StepDown;
    public float StepDownAmt;
    public float WalkInterp;
    public bool Collide;
    public bool CheckWalkable;
    public float WalkableAllowance;

    public PhysicsPolygon? Walkable;
    public Sphere WalkableCheckPos;
    public Vector3 WalkableUp;
    public AFrame WalkableFrame;

    /// <summary>The cell whose landblock <see cref="WalkableFrame"/> is expressed in.</summary>
    public CellId WalkableFrameCell;
    public float WalkableScale = 1;

    public bool NegPolyHit;
    public bool NegStepUp;
    public Vector3 NegCollisionNormal;

    public bool ObstructionEthereal;
    public bool HitsInteriorCell;
    public bool BuildingCheck;
    public bool CellArrayValid;
    public bool PlacementAllowsSliding = true;

    /// <summary>Retail <c>init_path</c>: the sweep starts anchored to the cell the object is already in.</summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public void InitPath(ObjCell? beginCell, Position? beginPos, Position endPos)
    {
        BeginCell = beginCell;
        HasBeginPos = beginPos.HasValue;
        BeginPos = beginPos ?? endPos;
        EndPos = endPos;
        InsertType = beginPos.HasValue ? InsertType.Transition : InsertType.Placement;
        CurPos = beginPos ?? endPos;
        CurCell = beginCell;
        StepUp = StepDown = Collide = CheckWalkable = NegPolyHit = NegStepUp = false;
        ObstructionEthereal = HitsInteriorCell = BuildingCheck = CellArrayValid = false;
        Walkable = null;
        WalkInterp = 1;
        PlacementAllowsSliding = true;
        CacheGlobalCurrCenter();
    }

    /// <summary>Retail <c>init_sphere</c>: at most two spheres, scaled.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    public void InitSphere(ReadOnlySpan<Sphere> spheres, float scale)
    {
        NumSphere = Math.Min(spheres.Length, 2);
        for (int i = 0; i < NumSphere; i++)
            LocalSphere[i] = new Sphere(spheres[i].Center * scale, spheres[i].Radius * scale);
        LocalLowPoint = LocalSphere[0].Center - new Vector3(0, 0, LocalSphere[0].Radius);
    }

    [MethodImpl(SweepCompilation.HotInline)]
    public void SetCheckPos(Position position, ObjCell? cell)
    {
        CheckPos = position;
        CheckCell = cell;
        CellArrayValid = false;
        CacheGlobalSphere();
    }

    [MethodImpl(SweepCompilation.Hot)]
    public void AddOffsetToCheckPos(Vector3 offset)
    {
        CellArrayValid = false;
        CheckPos = Moved(CheckPos, offset);
        for (int i = 0; i < NumSphere; i++) GlobalSphere[i] = new Sphere(GlobalSphere[i].Center + offset, GlobalSphere[i].Radius);
        GlobalLowPoint += offset;
    }

    /// <summary>Retail <c>adjust_check_pos</c>: rename the candidate's cell; an outdoor id rebases the frame into its landblock.</summary>
    [MethodImpl(SweepCompilation.Hot)]
    public void AdjustCheckPos(CellId cellId)
    {
        if (cellId.IsOutdoor)
        {
            var offset = LandDefs.GetBlockOffset(cellId, CheckPos.Cell);
            CheckPos = Moved(CheckPos, offset);
            for (int i = 0; i < NumSphere; i++) GlobalSphere[i] = new Sphere(GlobalSphere[i].Center + offset, GlobalSphere[i].Radius);
            GlobalLowPoint += offset;
        }
        CheckPos = CheckPos with { Cell = cellId };
    }

    [MethodImpl(SweepCompilation.Hot)]
    public void CacheGlobalCurrCenter()
    {
        for (int i = 0; i < NumSphere; i++) GlobalCurrCenter[i] = CurPos.Frame.LocalToGlobal(LocalSphere[i].Center);
    }

    [MethodImpl(SweepCompilation.HotInline)]
    public void CacheGlobalSphere()
    {
        for (int i = 0; i < NumSphere; i++)
            GlobalSphere[i] = new Sphere(CheckPos.Frame.LocalToGlobal(LocalSphere[i].Center), LocalSphere[i].Radius);
        GlobalLowPoint = CheckPos.Frame.LocalToGlobal(LocalLowPoint);
    }

    /// <summary>
    /// Retail <c>cache_localspace_sphere</c>: the current and candidate spheres in the frame of a cell or part
    /// (<paramref name="frame"/>, landblock-local to <paramref name="frameCell"/>), divided by the part's scale.
    /// </summary>
    [MethodImpl(SweepCompilation.HotInline)]
    public void CacheLocalSpaceSphere(AFrame frame, CellId frameCell, float scale)
    {
        float inv = 1 / scale;
        var curOffset = LandDefs.GetBlockOffset(CurPos.Cell, frameCell);
        var checkOffset = LandDefs.GetBlockOffset(CheckPos.Cell, frameCell);
        for (int i = 0; i < NumSphere; i++)
        {
            LocalSpaceCurrCenter[i] = frame.GlobalToLocal(GlobalCurrCenter[i] - curOffset) * inv;
            LocalSpaceSphere[i] = new Sphere(frame.GlobalToLocal(GlobalSphere[i].Center - checkOffset) * inv, LocalSphere[i].Radius * inv);
        }
        LocalSpaceFrame = frame;
        LocalSpaceCell = frameCell;
        LocalSpaceZ = frame.GlobalToLocalVector(Vector3.UnitZ);
    }

    public void SaveCheckPos()
    {
        BackupCell = CheckCell;
        BackupCheckPos = CheckPos;
    }

    public void RestoreCheckPos() => SetCheckPos(BackupCheckPos, BackupCell);

    /// <summary>Retail <c>set_collide</c>: an airborne hit arms the landing test of the next attempt.</summary>
    public void SetCollide(Vector3 collisionNormal)
    {
        Collide = true;
        SaveCheckPos();
        StepUpNormal = collisionNormal;
        WalkInterp = 1;
    }

    /// <summary>Retail <c>set_neg_poly_hit</c>: overlapping a polygon while moving away from its face; resolved later.</summary>
    public void SetNegPolyHit(bool stepUp, Vector3 collisionNormal)
    {
        NegStepUp = stepUp;
        NegPolyHit = true;
        NegCollisionNormal = -collisionNormal;
    }

    public void SetWalkable(Sphere sphere, PhysicsPolygon polygon, Vector3 up, AFrame frame, CellId frameCell, float scale)
    {
        WalkableCheckPos = sphere;
        Walkable = polygon;
        WalkableUp = up;
        WalkableFrame = frame;
        WalkableFrameCell = frameCell;
        WalkableScale = scale;
    }

    /// <summary>Retail <c>check_walkables</c>: the remembered walkable polygon is still under the sphere (at half radius).</summary>
    public bool CheckWalkables() =>
        Walkable == null || Walkable.CheckWalkable(new Sphere(WalkableCheckPos.Center, WalkableCheckPos.Radius * 0.5f), WalkableUp);

    /// <summary>Block offset from the current position's landblock to the candidate's.</summary>
    public Vector3 CurToCheckBlockOffset => LandDefs.GetBlockOffset(CurPos.Cell, CheckPos.Cell);

    private static Position Moved(Position p, Vector3 offset) => new(p.Cell, new AFrame(p.Frame.Origin + offset, p.Frame.Orientation));
}

/// <summary>
/// The sweep's two spheres' worth of something (retail's at most two spheres), held in the <see cref="SpherePath"/>
/// itself rather than in an array of its own: one load less and no bounds check on every access of the hot loops.
/// </summary>
[System.Runtime.CompilerServices.InlineArray(2)]
internal struct Two<T>
{
    private T _first;
}
