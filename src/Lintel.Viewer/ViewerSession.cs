using System.Collections.Concurrent;
using System.Diagnostics;
using System.Numerics;
using Lintel.Physics;
using Lintel.Visibility;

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

    /// <summary>Upward speed of a jump (m/s): about a metre's rise under retail gravity.</summary>
    public const float JumpSpeed = 4.5f;

    private readonly PView _pview;
    private readonly FramePlanBuffer _plan = new();
    private readonly FrameEncoder _encoder = new();
    private readonly byte[] _sendBuffer;
    private int _sendLength;
    private int _sendBusy;
    private int _frameReady;
    private bool _jumpHeld;

    public ViewerSession(ushort id, PhysicsBody body, PView pview, ViewerCamera eye, float eyeHeight)
    {
        Id = id;
        Body = body;
        _pview = pview;
        Eye = eye;
        EyeHeight = eyeHeight;
        _sendBuffer = new byte[64 * 1024];
    }

    public ushort Id { get; }
    public PhysicsBody Body { get; }

    /// <summary>The first-person eye: its viewer sphere swept every frame from the body's cell up to the eye, carrying the eye's cell (PView's root).</summary>
    public ViewerCamera Eye { get; }

    public float EyeHeight { get; }
    public InputState Input { get; set; }
    public float Aspect { get; set; } = 16f / 9;
    public float Fov { get; set; } = 70;

    /// <summary>Text messages (cell changes, errors) waiting for the socket.</summary>
    public ConcurrentQueue<string> Outbox { get; } = new();

    /// <summary>Released whenever there is something to send.</summary>
    public SemaphoreSlim Signal { get; } = new(0);

    /// <summary>Frames not sent because the socket was still busy with the previous one.</summary>
    public long DroppedFrames;

    public long FramesSent;

    public bool Closed { get; set; }

    /// <summary>The camera: first person at the eye (as last swept), in the eye cell's landblock frame.</summary>
    public Camera Camera
    {
        get
        {
            var e = Eye.Position;
            return new Camera(e.Cell.Landblock, e.Frame.Origin, Input.Yaw, Input.Pitch, Fov, Aspect);
        }
    }

    /// <summary>PView's root: the eye's cell (the body's only before the eye has ever been swept, which a placed body's never fails).</summary>
    public Lintel.World.CellId Root => Eye.Cell?.Id ?? Body.CellId;

    /// <summary>The walk velocity the input asks for (horizontal, from the heading) and a jump when on the ground.</summary>
    public void Advance(double seconds)
    {
        var input = Input;
        float speed = input.Walk ? WalkSpeed : RunSpeed;
        float yaw = input.Yaw * MathF.PI / 180;
        var forward = new Vector3(MathF.Sin(yaw), MathF.Cos(yaw), 0);
        var right = new Vector3(forward.Y, -forward.X, 0);
        var move = forward * input.Forward + right * input.Strafe;
        if (move.LengthSquared() > 1) move = Vector3.Normalize(move);
        if (input.Jump && !_jumpHeld && Body.OnWalkable) Body.Velocity += new Vector3(0, 0, JumpSpeed);
        _jumpHeld = input.Jump;
        Body.Tick(seconds, move * speed);
    }

    /// <summary>
    /// The eye swept up from the body (its cell carried from the body's), PView from the eye's cell, then the frame
    /// message; returns the frame's server cost in ticks.
    /// </summary>
    public ReadOnlySpan<byte> BuildFrame(uint tick, IBodyDirectory bodies, out long pviewTicks)
    {
        Eye.UpdateFirstPerson(Body, new Vector3(0, 0, EyeHeight));
        long t0 = Stopwatch.GetTimestamp();
        _pview.BuildFrame(Camera, Root, _plan);
        pviewTicks = Stopwatch.GetTimestamp() - t0;
        var p = Body.Position;
        var state = new FrameBody(tick, Body.CellId, Root, p.Frame.Origin, Input.Yaw, Body.OnWalkable, Body.InContact, (uint)Math.Min(uint.MaxValue, pviewTicks * 1_000_000_000L / Stopwatch.Frequency));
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
            return;
        }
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

    public void Post(string text)
    {
        Outbox.Enqueue(text);
        Signal.Release();
    }
}
