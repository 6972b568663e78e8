using System.Collections.Concurrent;
using System.Diagnostics;
using System.Numerics;
using Lintel.Physics;
using Lintel.Visibility;
using Lintel.World;

namespace Lintel.Viewer;

/// <summary>
/// One browser session's truth on the server: its physics body (in the shared <see cref="ObjectShadows"/>), what
/// the player holds down, and the PView, plan and encoder that turn each tick into a frame. Stepped only by the
/// <see cref="Simulation"/>'s thread; the socket side only posts messages in and takes frames out.
/// </summary>
internal sealed class ViewerSession
{
    /// <summary>Retail's WalkForward speed (m/s); running is <see cref="RunSpeed"/>.</summary>
    public const float WalkSpeed = 3.12f;

    /// <summary>Retail's RunForward speed at run rate 1 (m/s).</summary>
    public const float RunSpeed = 4.0f;

    /// <summary>
    /// How long the jump key must be held for a full jump (s): retail fills its power bar while the key is held and
    /// jumps with the bar's extent on release. The fill time is this viewer's choice (no source we can read names it).
    /// </summary>
    public const float JumpChargeSeconds = 1.0f;

    /// <summary>The jump skill the viewer's bodies jump with (retail's formula wants one; a fresh character's is about this).</summary>
    public const uint JumpSkill = 100;

    /// <summary>Retail's gravity (m/s², downwards), as the physics steps it.</summary>
    private const float RetailGravity = 9.8f;

    /// <summary>Text messages a session may have waiting for its socket; past this it is dropped (a page that does not read).</summary>
    public const int MaxQueuedTexts = 256;

    /// <summary>
    /// Frames in a row the socket may still be busy for (15 s); past this the session is dropped (a page that does not
    /// read). Frames are never queued (one waits at most), so this bounds no memory: it only tells a dead reader from a
    /// page on a machine so loaded that it reads late.
    /// </summary>
    public const int MaxFramesBehind = 450;

    private readonly PView _pview;
    private readonly FramePlanBuffer _plan = new();
    private readonly FrameEncoder _encoder = new();
    private readonly byte[] _sendBuffer;
    private int _sendLength;
    private int _sendBusy;
    private int _frameReady;
    private int _framesBehind;
    private int _queuedTexts;
    private long _chargeStartTick = -1;
    private float _pendingJump = -1;
    private readonly ViewerCamera _eye;
    private string? _closeReason;
    private readonly object _closeLock = new();

    public ViewerSession(ushort id, PhysicsBody body, PView pview, ViewerCamera eye, float eyeHeight)
    {
        Id = id;
        Body = body;
        _pview = pview;
        _eye = eye;
        EyeHeight = eyeHeight;
        // First person: the camera's pivot is the eye itself, so the sweep from the body's cell to the eye carries
        // the eye's cell (retail SmartBox::update_viewer with a zero-length boom).
        _eye.PivotOffset = new Vector3(0, 0, eyeHeight);
        _sendBuffer = new byte[64 * 1024];
    }

    public ushort Id { get; }
    public PhysicsBody Body { get; }
    public float EyeHeight { get; }
    public InputState Input { get; set; }
    public float Aspect { get; set; } = 16f / 9;
    public float Fov { get; set; } = 70;

    /// <summary>Text messages (cell changes, errors) waiting for the socket.</summary>
    private ConcurrentQueue<string> Outbox { get; } = new();

    /// <summary>Released whenever there is something to send.</summary>
    public SemaphoreSlim Signal { get; } = new(0);

    /// <summary>Why the server is closing this session's socket (null while it is open); set once, by <see cref="Drop"/>.</summary>
    public string? CloseReason => Volatile.Read(ref _closeReason);

    /// <summary>The close code sent with <see cref="CloseReason"/>.</summary>
    public System.Net.WebSockets.WebSocketCloseStatus CloseStatus { get; private set; }

    /// <summary>Cancelled a moment after <see cref="Drop"/>: a socket that cannot even take its close frame is aborted.</summary>
    public CancellationTokenSource Abort { get; } = new();

    /// <summary>The most text messages that were waiting at once (for tests: never above <see cref="MaxQueuedTexts"/>).</summary>
    public int PeakQueuedTexts;

    /// <summary>Frames not sent because the socket was still busy with the previous one.</summary>
    public long DroppedFrames;

    public long FramesSent;

    public bool Closed { get; set; }

    /// <summary>A teleport is placing the body (its cell change is reported as the teleport, not as a crossing).</summary>
    public bool Teleporting { get; set; }

    /// <summary>The eye's cell, PView's root (the body's when the eye has none): carried from the body's cell by <see cref="ViewerCamera"/>.</summary>
    public CellId EyeCell => _eye.CellId != CellId.None ? _eye.CellId : Body.CellId;

    /// <summary>The camera: first person at the body's eye, in the eye's landblock frame.</summary>
    public Camera Camera
    {
        get
        {
            if (_eye.CellId != CellId.None) return new Camera(_eye.Position.Cell.Landblock, _eye.Position.Frame.Origin, Input.Yaw, Input.Pitch, Fov, Aspect);
            var p = Body.Position;
            return new Camera(p.Cell.Landblock, p.Frame.Origin + new Vector3(0, 0, EyeHeight), Input.Yaw, Input.Pitch, Fov, Aspect);
        }
    }

    /// <summary>How far the jump is charged, 0…1 (0 when the key is not held).</summary>
    public float JumpCharge(uint tick) => _chargeStartTick < 0 ? 0 : Math.Min(1f, (float)((tick - _chargeStartTick) * Simulation.TickSeconds / JumpChargeSeconds));

    /// <summary>
    /// A new input state, in the order the page sent it. The jump key's edges are taken here, not at the tick, so a
    /// press and release that arrive within one tick still jump: a press on walkable ground starts the charge, a
    /// press in the air is dropped (retail <c>CMotionInterp::jump_charge_is_allowed</c> refuses a charge off the
    /// ground); a release jumps with the charge's extent at the next tick. The extent is the hold the page measured from
    /// its key events when it sends one (retail's client measures the charge and sends it with the jump), so a page or
    /// a network that delays the release's message does not turn a tap into a charged jump; else the ticks between the
    /// two messages.
    /// </summary>
    public void ApplyInput(InputState input, uint tick)
    {
        bool wasHeld = Input.Jump;
        if (input.Jump && !wasHeld) _chargeStartTick = Body.OnWalkable ? tick : -1;
        else if (!input.Jump && wasHeld && _chargeStartTick >= 0)
        {
            _pendingJump = input.JumpHeld is float held ? Math.Min(1f, held / JumpChargeSeconds) : JumpCharge(tick);
            _chargeStartTick = -1;
        }
        Input = input;
    }

    /// <summary>
    /// The upward speed of a jump of <paramref name="extent"/> (0…1): retail <c>CMotionInterp::get_jump_v_z</c> asks the
    /// weenie, which (as ACE's <c>MovementSystem.GetJumpHeight</c> ports it) takes a height of
    /// (skill / (skill + 1300) · 22.2 + 0.05) · extent metres, at least 0.35 m, and leaves the ground at √(2 g h).
    /// </summary>
    public static float JumpVelocity(float extent)
    {
        float power = Math.Clamp(extent, 0f, 1f);
        float height = Math.Max(0.35f, (JumpSkill / (JumpSkill + 1300f) * 22.2f + 0.05f) * power);
        return MathF.Sqrt(2 * RetailGravity * height);
    }

    /// <summary>The walk velocity the input asks for (horizontal, from the heading), and a released jump when on the ground.</summary>
    public void Advance(double seconds)
    {
        var input = Input;
        float speed = input.Walk ? WalkSpeed : RunSpeed;
        float yaw = input.Yaw * MathF.PI / 180;
        var forward = new Vector3(MathF.Sin(yaw), MathF.Cos(yaw), 0);
        var right = new Vector3(forward.Y, -forward.X, 0);
        var move = forward * input.Forward + right * input.Strafe;
        if (move.LengthSquared() > 1) move = Vector3.Normalize(move);
        if (_pendingJump >= 0)
        {
            // Retail CMotionInterp::jump → get_leave_ground_velocity: the motion's velocity with the jump's upward
            // speed. A release in the air (the body walked off a ledge while charging) is dropped, as retail refuses it.
            if (Body.OnWalkable)
            {
                Body.Velocity = move * speed + new Vector3(0, 0, JumpVelocity(_pendingJump));
                Jumps++;
            }
            _pendingJump = -1;
        }
        Body.Tick(seconds, move * speed);
    }

    /// <summary>Jumps that left the ground (for tests).</summary>
    public int Jumps;

    /// <summary>PView from the eye's cell, then the frame message; returns the frame's server cost in ticks.</summary>
    public ReadOnlySpan<byte> BuildFrame(uint tick, IBodyDirectory bodies, out long pviewTicks)
    {
        long t0 = Stopwatch.GetTimestamp();
        var p = Body.Position;
        _eye.Update(Body, new Position(p.Cell, new AFrame(p.Frame.Origin + new Vector3(0, 0, EyeHeight), Quaternion.Identity)));
        _pview.BuildFrame(Camera, EyeCell, _plan);
        pviewTicks = Stopwatch.GetTimestamp() - t0;
        var state = new FrameBody(tick, Body.CellId, EyeCell, p.Frame.Origin, Input.Yaw, Body.OnWalkable, Body.InContact, JumpCharge(tick), _chargeStartTick >= 0,
            (uint)Math.Min(uint.MaxValue, pviewTicks * 1_000_000_000L / Stopwatch.Frequency));
        _encoder.Encode(_plan, state, bodies);
        return _encoder.Frame;
    }

    /// <summary>The plan of the last frame (for tests).</summary>
    public FramePlanBuffer LastPlan => _plan;

    /// <summary>Hands a frame to the socket if it is free (copied, so the next tick can encode at once); else counts it dropped.</summary>
    public void Offer(ReadOnlySpan<byte> frame)
    {
        if (frame.Length > _sendBuffer.Length || Interlocked.CompareExchange(ref _sendBusy, 1, 0) != 0)
        {
            Interlocked.Increment(ref DroppedFrames);
            if (++_framesBehind >= MaxFramesBehind)
                DropSlow(System.Net.WebSockets.WebSocketCloseStatus.PolicyViolation, $"the page fell {MaxFramesBehind} frames behind (it is not reading)");
            return;
        }
        _framesBehind = 0;
        frame.CopyTo(_sendBuffer);
        _sendLength = frame.Length;
        Volatile.Write(ref _frameReady, 1); // published only once the copy is whole
        Signal.Release();
    }

    /// <summary>The frame handed over, if any (the socket side calls <see cref="FrameSent"/> when done with it).</summary>
    public ReadOnlyMemory<byte> PendingFrame => Volatile.Read(ref _frameReady) == 1 ? _sendBuffer.AsMemory(0, _sendLength) : ReadOnlyMemory<byte>.Empty;

    public void FrameSent()
    {
        Interlocked.Increment(ref FramesSent);
        Volatile.Write(ref _frameReady, 0);
        Volatile.Write(ref _sendBusy, 0);
    }

    /// <summary>Queues a text message; a session with <see cref="MaxQueuedTexts"/> already waiting is dropped instead.</summary>
    public void Post(string text)
    {
        if (CloseReason != null) return;
        int queued = Interlocked.Increment(ref _queuedTexts);
        if (queued > MaxQueuedTexts)
        {
            Interlocked.Decrement(ref _queuedTexts);
            DropSlow(System.Net.WebSockets.WebSocketCloseStatus.PolicyViolation, $"{MaxQueuedTexts} messages wait unread (the page is not reading)");
            return;
        }
        if (queued > PeakQueuedTexts) PeakQueuedTexts = queued;
        Outbox.Enqueue(text);
        Signal.Release();
    }

    /// <summary>Takes the next text message for the socket.</summary>
    public bool TryTakeText(out string text)
    {
        if (!Outbox.TryDequeue(out text!)) return false;
        Interlocked.Decrement(ref _queuedTexts);
        return true;
    }

    /// <summary>
    /// Closes the session: the socket's sender sends <paramref name="reason"/> as the close frame's reason (the page
    /// shows it) and the socket is aborted half a second later if it has not closed by then. The first reason wins.
    /// </summary>
    public void Drop(System.Net.WebSockets.WebSocketCloseStatus status, string reason)
    {
        lock (_closeLock)
        {
            if (_closeReason != null) return;
            CloseStatus = status; // before the reason is published: a reader that sees the reason sees its code
            Volatile.Write(ref _closeReason, CloseText(reason));
        }
        Signal.Release();
        try
        {
            Abort.CancelAfter(TimeSpan.FromMilliseconds(500));
        }
        catch (ObjectDisposedException)
        {
        }
    }

    /// <summary>Dropped for not reading: its frames or texts were backed up past their bounds.</summary>
    public bool SlowReader { get; private set; }

    private void DropSlow(System.Net.WebSockets.WebSocketCloseStatus status, string reason)
    {
        if (CloseReason == null) SlowReader = true;
        Drop(status, reason);
    }

    /// <summary>A close frame's reason holds at most 123 bytes of UTF-8 (RFC 6455 §5.5): longer text is cut.</summary>
    public static string CloseText(string text)
    {
        if (System.Text.Encoding.UTF8.GetByteCount(text) <= 123) return text;
        int n = Math.Min(text.Length, 120);
        while (n > 0 && System.Text.Encoding.UTF8.GetByteCount(text.AsSpan(0, n)) > 120) n--;
        if (n > 0 && char.IsHighSurrogate(text[n - 1])) n--;
        return string.Concat(text.AsSpan(0, n), "…");
    }
}
