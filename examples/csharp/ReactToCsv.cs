// The C example (examples/c_runtime/react_csv.c) in C#, through bindings/csharp: what a Unity
// script does each tick, as a console program.
//
//   mcs ReactToCsv.cs ../../bindings/csharp/ReactganRuntime.cs -out:react_csv.exe
//   LD_LIBRARY_PATH=build/lib mono react_csv.exe MODEL A.csv [B_START.csv] > B.csv
using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using Reactgan;

static class ReactToCsv
{
    // One pose a line, 45 numbers; a first line that is not numbers is a header.
    static float[] ReadPoses(string path)
    {
        var values = new List<float>();
        foreach (string line in File.ReadLines(path))
        {
            string[] fields = line.Split(',');
            if (!float.TryParse(fields[0], NumberStyles.Float, CultureInfo.InvariantCulture, out _))
                continue;
            values.AddRange(fields.Select(f => float.Parse(f, CultureInfo.InvariantCulture)));
        }
        return values.ToArray();
    }

    static void Print(float[] poses, int offset)
    {
        var fields = new string[Model.PoseFloats];
        for (int i = 0; i < Model.PoseFloats; ++i)
            fields[i] = poses[offset + i].ToString("G9", CultureInfo.InvariantCulture);  // exact
        Console.WriteLine(string.Join(",", fields));
    }

    static int Main(string[] args)
    {
        if (args.Length < 2 || args.Length > 3)
        {
            Console.Error.WriteLine("usage: react_csv.exe MODEL A.csv [B_START.csv] > B.csv");
            return 2;
        }
        try
        {
            float[] a = ReadPoses(args[1]);
            float[] start = args.Length == 3 ? ReadPoses(args[2]).Take(Model.PoseFloats).ToArray() : null;
            using (var model = new Model(args[0]))
            {
                if (!model.CanStream)
                {
                    float[] b = model.React(a, 15.0f, start);
                    for (int f = 0; f < b.Length; f += Model.PoseFloats) Print(b, f);
                    return 0;
                }
                using (Reactor reactor = model.Stream(start))
                {
                    var pose = new float[Model.PoseFloats];
                    var frame = new float[Model.PoseFloats];
                    for (int f = 0; f < a.Length; f += Model.PoseFloats)
                    {
                        Array.Copy(a, f, frame, 0, Model.PoseFloats);
                        if (reactor.Step(frame, pose)) Print(pose, 0);
                    }
                    float[] rest = reactor.Finish();
                    for (int f = 0; f < rest.Length; f += Model.PoseFloats) Print(rest, f);
                }
            }
            return 0;
        }
        catch (ReactganException error)
        {
            Console.Error.WriteLine("react_csv: " + error.Message);
            return 1;
        }
    }
}
