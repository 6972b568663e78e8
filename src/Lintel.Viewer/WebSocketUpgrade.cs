using System.Collections.Concurrent;
using System.Net.WebSockets;
using System.Security.Cryptography;
using System.Text;
using Microsoft.AspNetCore.Http;
using Microsoft.AspNetCore.Http.Features;

namespace Lintel.Viewer;

/// <summary>
/// The WebSocket handshake (RFC 6455 §4.2), done here rather than by ASP.NET's middleware so the socket can sit on a
/// <see cref="TextFrameStream"/>: .NET's WebSocket fails the whole connection on a text frame that is not UTF-8
/// (and offers no switch), where the protocol promises such a message an error reply and the session goes on.
/// </summary>
internal static class WebSocketUpgrade
{
    private const string Guid = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11";

    /// <summary>Whether <paramref name="context"/> asks for a WebSocket this server can accept.</summary>
    public static bool IsRequest(HttpContext context) =>
        HttpMethods.IsGet(context.Request.Method)
        && context.Features.Get<IHttpUpgradeFeature>() is { IsUpgradableRequest: true }
        && context.Request.Headers.Upgrade.ToString().Equals("websocket", StringComparison.OrdinalIgnoreCase)
        && context.Request.Headers.SecWebSocketVersion.ToString() == "13"
        && context.Request.Headers.SecWebSocketKey.ToString().Length > 0;

    /// <summary>Accepts the upgrade: the socket and the stream that says which of its messages the client sent as text.</summary>
    public static async Task<(WebSocket Socket, TextFrameStream Stream)> AcceptAsync(HttpContext context)
    {
        string key = context.Request.Headers.SecWebSocketKey.ToString();
        // SHA-1 is what RFC 6455 prescribes for the accept key; it protects nothing here.
#pragma warning disable CA5350
        string accept = Convert.ToBase64String(SHA1.HashData(Encoding.ASCII.GetBytes(key.Trim() + Guid)));
#pragma warning restore CA5350
        context.Response.Headers.Connection = "Upgrade";
        context.Response.Headers.Upgrade = "websocket";
        context.Response.Headers.SecWebSocketAccept = accept;
        var raw = await context.Features.Get<IHttpUpgradeFeature>()!.UpgradeAsync();
        var stream = new TextFrameStream(raw);
        var socket = WebSocket.CreateFromStream(stream, new WebSocketCreationOptions { IsServer = true, KeepAliveInterval = TimeSpan.FromSeconds(20) });
        return (socket, stream);
    }
}

/// <summary>
/// Passes a client's WebSocket frames through unchanged but for one bit: a text message's first frame is relabelled
/// binary (opcode 1 → 2), and the stream remembers, message by message, which ones were text. The socket above then
/// hands over every message's bytes without judging their UTF-8, and the server judges them itself
/// (<see cref="ClientMessage.Parse"/>: invalid UTF-8 is an error reply). Frames from the server pass untouched.
/// </summary>
internal sealed class TextFrameStream(Stream inner) : Stream
{
    private enum Part { Opcode, Length, ExtendedLength, Mask, Payload }

    private readonly ConcurrentQueue<bool> _messages = new();
    private Part _part = Part.Opcode;
    private bool _masked;
    private int _extendedLeft;
    private int _maskLeft;
    private ulong _payloadLeft;

    /// <summary>Whether the next data message the socket delivers was sent as text (call once per whole message).</summary>
    public bool NextMessageWasText() => _messages.TryDequeue(out bool text) && text;

    public override async ValueTask<int> ReadAsync(Memory<byte> buffer, CancellationToken cancellationToken = default)
    {
        int n = await inner.ReadAsync(buffer, cancellationToken);
        Relabel(buffer.Span[..n]);
        return n;
    }

    public override int Read(byte[] buffer, int offset, int count)
    {
        int n = inner.Read(buffer, offset, count);
        Relabel(buffer.AsSpan(offset, n));
        return n;
    }

    public override Task<int> ReadAsync(byte[] buffer, int offset, int count, CancellationToken cancellationToken) =>
        ReadAsync(buffer.AsMemory(offset, count), cancellationToken).AsTask();

    /// <summary>Walks the frame headers in bytes just read (RFC 6455 §5.2), relabelling text data frames.</summary>
    private void Relabel(Span<byte> bytes)
    {
        int i = 0;
        while (i < bytes.Length)
        {
            switch (_part)
            {
                case Part.Opcode:
                    int opcode = bytes[i] & 0x0F;
                    if (opcode == 1)
                    {
                        bytes[i] = (byte)((bytes[i] & 0xF0) | 2);
                        _messages.Enqueue(true);
                    }
                    else if (opcode == 2) _messages.Enqueue(false);
                    i++;
                    _part = Part.Length;
                    break;
                case Part.Length:
                    _masked = (bytes[i] & 0x80) != 0;
                    int length = bytes[i] & 0x7F;
                    i++;
                    _payloadLeft = 0;
                    if (length < 126)
                    {
                        _payloadLeft = (ulong)length;
                        AfterLength();
                    }
                    else
                    {
                        _extendedLeft = length == 126 ? 2 : 8;
                        _part = Part.ExtendedLength;
                    }
                    break;
                case Part.ExtendedLength:
                    _payloadLeft = (_payloadLeft << 8) | bytes[i];
                    i++;
                    if (--_extendedLeft == 0) AfterLength();
                    break;
                case Part.Mask:
                    i++;
                    if (--_maskLeft == 0) _part = _payloadLeft > 0 ? Part.Payload : Part.Opcode;
                    break;
                case Part.Payload:
                    int skip = (int)Math.Min(_payloadLeft, (ulong)(bytes.Length - i));
                    i += skip;
                    _payloadLeft -= (ulong)skip;
                    if (_payloadLeft == 0) _part = Part.Opcode;
                    break;
            }
        }
    }

    private void AfterLength()
    {
        if (_masked)
        {
            _maskLeft = 4;
            _part = Part.Mask;
        }
        else _part = _payloadLeft > 0 ? Part.Payload : Part.Opcode;
    }

    public override ValueTask WriteAsync(ReadOnlyMemory<byte> buffer, CancellationToken cancellationToken = default) => inner.WriteAsync(buffer, cancellationToken);

    public override void Write(byte[] buffer, int offset, int count) => inner.Write(buffer, offset, count);

    public override Task WriteAsync(byte[] buffer, int offset, int count, CancellationToken cancellationToken) => inner.WriteAsync(buffer, offset, count, cancellationToken);

    public override Task FlushAsync(CancellationToken cancellationToken) => inner.FlushAsync(cancellationToken);

    public override void Flush() => inner.Flush();

    public override bool CanRead => true;

    public override bool CanSeek => false;

    public override bool CanWrite => true;

    public override long Length => throw new NotSupportedException();

    public override long Position
    {
        get => throw new NotSupportedException();
        set => throw new NotSupportedException();
    }

    public override long Seek(long offset, SeekOrigin origin) => throw new NotSupportedException();

    public override void SetLength(long value) => throw new NotSupportedException();

    protected override void Dispose(bool disposing)
    {
        if (disposing) inner.Dispose();
        base.Dispose(disposing);
    }

    public override ValueTask DisposeAsync() => inner.DisposeAsync();
}
