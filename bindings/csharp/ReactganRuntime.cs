// reactgan's C API (bindings/c/reactgan_runtime.h) for C#: P/Invoke declarations in
// Reactgan.Native, one for one with the header (tests/bindings/csharp_signatures_test.py
// checks them), and Model and Reactor classes that own the native handles. For Unity: put
// this file in Assets/ and libreactgan_runtime.so (or .dll, .dylib) in Assets/Plugins/.
using System;
using System.Runtime.InteropServices;

namespace Reactgan
{
    public enum Status
    {
        Ok = 0,
        ErrorArgument = 1,
        ErrorInput = 2,
        ErrorOutOfMemory = 3,
        ErrorInternal = 4,
    }

    public static class Native
    {
        const string Library = "reactgan_runtime";

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern IntPtr reactgan_version();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern IntPtr reactgan_last_error();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int reactgan_joint_count();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern IntPtr reactgan_joint_name(int joint);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern Status reactgan_model_load(
            [MarshalAs(UnmanagedType.LPUTF8Str)] string path, out IntPtr model);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void reactgan_model_free(IntPtr model);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern float reactgan_model_fps(IntPtr model);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int reactgan_model_can_stream(IntPtr model);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int reactgan_model_lookahead(IntPtr model);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern Status reactgan_react(IntPtr model, float[] a, int frames, float fps,
                                                   float[] bStart, [Out] float[] b);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern Status reactgan_reactor_create(IntPtr model, float[] bStart,
                                                            out IntPtr reactor);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern Status reactgan_reactor_create_at_rate(IntPtr model, float[] bStart,
                                                                    float fps, out IntPtr reactor);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern Status reactgan_reactor_step(IntPtr reactor, float[] a,
                                                          [Out] float[] b, out int bReady);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern Status reactgan_reactor_finish(IntPtr reactor, [Out] float[] b,
                                                            int capacity, out int bCount);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern Status reactgan_reactor_reset(IntPtr reactor);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int reactgan_reactor_frames(IntPtr reactor);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int reactgan_reactor_pending(IntPtr reactor);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void reactgan_reactor_free(IntPtr reactor);

        // The reason of the last failure on this thread, as the library gives it.
        public static string LastError()
        {
            return Marshal.PtrToStringAnsi(reactgan_last_error()) ?? "";
        }
    }

    public class ReactganException : Exception
    {
        public Status Status { get; }
        public ReactganException(Status status, string message) : base(message) { Status = status; }

        internal static void ThrowIfFailed(Status status)
        {
            if (status != Status.Ok) throw new ReactganException(status, Native.LastError());
        }
    }

    // A loaded model (a folder holding generator.safetensors). Poses are 45 floats: x, y, z
    // of the 15 joints in metres, +Y up (convert from Unity's left-handed axes by negating z).
    public sealed class Model : IDisposable
    {
        public const int PoseFloats = 45;
        internal IntPtr Handle { get; private set; }

        public Model(string path)
        {
            ReactganException.ThrowIfFailed(Native.reactgan_model_load(path, out IntPtr handle));
            Handle = handle;
        }

        public float Fps => Native.reactgan_model_fps(Handle);
        public bool CanStream => Native.reactgan_model_can_stream(Handle) != 0;
        public int Lookahead => Native.reactgan_model_lookahead(Handle);

        // B's reaction to a whole clip: a holds frames poses; bStart is B's first pose or null.
        public float[] React(float[] a, float fps, float[] bStart = null)
        {
            int frames = a.Length / PoseFloats;
            var b = new float[frames * PoseFloats];
            ReactganException.ThrowIfFailed(Native.reactgan_react(Handle, a, frames, fps, bStart, b));
            return b;
        }

        // fps: the rate Step is called at (a game's tick rate; 0: the model's).
        public Reactor Stream(float[] bStart = null, float fps = 0)
        {
            return new Reactor(this, bStart, fps);
        }

        public void Dispose()
        {
            Native.reactgan_model_free(Handle);
            Handle = IntPtr.Zero;
        }
    }

    // B frame by frame: Step(A's pose) each tick, at the rate given to Model.Stream.
    public sealed class Reactor : IDisposable
    {
        IntPtr handle;

        internal Reactor(Model model, float[] bStart, float fps)
        {
            ReactganException.ThrowIfFailed(
                Native.reactgan_reactor_create_at_rate(model.Handle, bStart, fps, out handle));
        }

        // A's next pose; true with B's pose in b once the look-ahead has filled.
        public bool Step(float[] a, float[] b)
        {
            ReactganException.ThrowIfFailed(Native.reactgan_reactor_step(handle, a, b, out int ready));
            return ready != 0;
        }

        // B's remaining poses once A has ended.
        public float[] Finish()
        {
            int pending = Native.reactgan_reactor_pending(handle);
            var rest = new float[pending * Model.PoseFloats];
            ReactganException.ThrowIfFailed(
                Native.reactgan_reactor_finish(handle, rest, pending, out int count));
            Array.Resize(ref rest, count * Model.PoseFloats);
            return rest;
        }

        public void Reset() { ReactganException.ThrowIfFailed(Native.reactgan_reactor_reset(handle)); }

        public void Dispose()
        {
            Native.reactgan_reactor_free(handle);
            handle = IntPtr.Zero;
        }
    }
}
