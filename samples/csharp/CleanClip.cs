// C# sample (Mono, as in Unity): checks that the bindings' struct layouts equal the C
// header's, loads a clip, cleans it with a progress callback, and reads the results.
//
// usage: mono CleanClip.exe CLIP LAYOUT.txt [START END]
//   LAYOUT.txt: "name size" and "name.field offset" lines printed by the C compiler
//   (samples/csharp/struct_layout.c), so the check compares against the real header.
// exit: 0 ok, 1 a call failed, 2 usage, 3 layout mismatch
using System;
using System.Collections.Generic;
using System.IO;
using System.Runtime.InteropServices;
using Poise;

static class CleanClip {
  static readonly Dictionary<string, Type> Structs = new Dictionary<string, Type> {
    {"poise_context_def", typeof(ContextDef)}, {"poise_import_def", typeof(ImportDef)},
    {"poise_clip_info", typeof(ClipInfo)}, {"poise_rig_info", typeof(RigInfo)},
    {"poise_link_info", typeof(LinkInfo)}, {"poise_contact_info", typeof(ContactInfo)},
    {"poise_progress", typeof(Progress)}, {"poise_solve_settings", typeof(SolveSettings)},
    {"poise_cleanup_def", typeof(CleanupDef)},
    {"poise_result_info", typeof(ResultInfo)}, {"poise_solver_step", typeof(SolverStep)},
    {"poise_validate_def", typeof(ValidateDef)}, {"poise_ragdoll_run", typeof(RagdollRun)},
    {"poise_validation_info", typeof(ValidationInfo)},
    {"poise_edit_def", typeof(EditDef)}, {"poise_transition_def", typeof(TransitionDef)},
    {"poise_edit_info", typeof(EditInfo)}, {"poise_edit_increment", typeof(EditIncrement)},
    {"poise_export_def", typeof(ExportDef)},
    {"poise_windows_def", typeof(WindowsDef)}, {"poise_windows_plan_info", typeof(WindowsPlanInfo)},
    {"poise_window_info", typeof(WindowInfo)},
  };

  static int CheckLayouts(string path) {
    int checks = 0, bad = 0;
    foreach (string line in File.ReadAllLines(path)) {
      string[] w = line.Split(' ');
      if (w.Length != 2) continue;
      long want = long.Parse(w[1]);
      string[] name = w[0].Split('.');
      long got = name.Length == 1 ? Marshal.SizeOf(Structs[name[0]])
                                  : (long)Marshal.OffsetOf(Structs[name[0]], name[1]);
      ++checks;
      if (got != want) {
        ++bad;
        Console.Error.WriteLine("layout: " + w[0] + " is " + got + " in C#, " + want + " in C");
      }
    }
    // The weights: the binding's names are the library's list, in its order.
    for (int i = 0; i <= Weight.Count; ++i) {
      IntPtr p = Native.poise_weight_name(i);
      string got = p == IntPtr.Zero ? null : Marshal.PtrToStringAnsi(p);
      string want = i < Weight.Count ? Weight.Names[i] : null;
      ++checks;
      if (got != want) {
        ++bad;
        Console.Error.WriteLine("weights: " + i + " is " + (got ?? "none") + " in the library, " + (want ?? "none") + " here");
      }
    }
    Console.WriteLine("layout: " + checks + " sizes, offsets and weight names checked, " + bad + " differ");
    return checks > 0 && bad == 0 ? 0 : 3;
  }

  static void Check(int status, IntPtr ctx, string what) {
    if (status != Status.Ok)
      throw new Exception(what + ": " + Native.StatusName(status) + ": " + Native.LastError(ctx));
  }

  static double[] Fetch(Func<double[], UIntPtr, UIntPtr> get) {
    UIntPtr need = get(null, UIntPtr.Zero);
    double[] v = new double[(long)need.ToUInt64()];
    get(v, need);
    return v;
  }

  static int Main(string[] args) {
    if (args.Length != 2 && args.Length != 4) {
      Console.Error.WriteLine("usage: CleanClip.exe CLIP LAYOUT.txt [START END]");
      return 2;
    }
    int layout = CheckLayouts(args[1]);
    if (layout != 0) return layout;
    if (Native.poise_check_version(Poise.Version.Header) != Status.Ok) {
      Console.Error.WriteLine("libpoise " + Native.Str(Native.poise_version_string()) + " does not fit these bindings");
      return 1;
    }

    // Delegates handed to native code must stay alive while it may call them.
    LogFn log = (user, level, message) => Console.Error.WriteLine("poise log " + level + ": " + Native.Str(message));
    int progressCalls = 0;
    ProgressFn progress = (IntPtr user, ref Progress p) => {
      ++progressCalls;
      if (p.iteration % 10 == 0)
        Console.Error.Write("\rstep " + (p.step + 1) + "/" + p.step_count + " iteration " + p.iteration + "   ");
      return 0;  // nonzero would cancel
    };

    IntPtr ctx = IntPtr.Zero;
    try {
      var cdef = new ContextDef();
      Native.poise_context_def_default(ref cdef);
      cdef.log_callback = Marshal.GetFunctionPointerForDelegate(log);
      Check(Native.poise_context_create(ref cdef, out ctx), IntPtr.Zero, "poise_context_create");

      var idef = new ImportDef();
      Native.poise_import_def_default(ref idef);
      IntPtr clip;
      Check(Native.poise_clip_load(ctx, args[0], ref idef, out clip), ctx, "poise_clip_load");
      var rig = new RigInfo { struct_size = (uint)Marshal.SizeOf(typeof(RigInfo)) };
      Check(Native.poise_clip_get_rig(clip, ref rig), ctx, "poise_clip_get_rig");
      var pelvis = new LinkInfo { struct_size = (uint)Marshal.SizeOf(typeof(LinkInfo)) };
      Check(Native.poise_clip_get_link(clip, 0, ref pelvis), ctx, "poise_clip_get_link");
      Console.WriteLine("rig: " + rig.link_count + " links, " + rig.height.ToString("F2") + " m, first link " +
                        pelvis.name);

      var def = new CleanupDef();
      Native.poise_cleanup_def_default(ref def);
      if (args.Length == 4) {
        def.range_start = double.Parse(args[2], System.Globalization.CultureInfo.InvariantCulture);
        def.range_end = double.Parse(args[3], System.Globalization.CultureInfo.InvariantCulture);
      }
      def.progress = Marshal.GetFunctionPointerForDelegate(progress);
      IntPtr result;
      int solve = Native.poise_clip_clean(clip, ref def, out result);
      Console.Error.WriteLine();
      if (result == IntPtr.Zero) Check(solve, ctx, "poise_clip_clean");

      var info = new ResultInfo { struct_size = (uint)Marshal.SizeOf(typeof(ResultInfo)) };
      Check(Native.poise_result_get_info(result, ref info), ctx, "poise_result_get_info");
      var step = new SolverStep { struct_size = (uint)Marshal.SizeOf(typeof(SolverStep)) };
      Check(Native.poise_result_get_step(result, info.step_count - 1, ref step), ctx, "poise_result_get_step");
      double[] x = Fetch((b, n) => { UIntPtr r; Native.poise_result_get_trajectory(result, b, n, out r); return r; });
      double[] w = Fetch((b, n) => { UIntPtr r; Native.poise_result_get_joint_wrenches(result, b, n, out r); return r; });
      double[] c = Fetch((b, n) => { UIntPtr r; Native.poise_result_get_contacts(result, b, n, out r); return r; });
      Console.WriteLine(info.status + ": " + info.frame_count + " frames, " + info.total_iterations + " iterations, " +
                        progressCalls + " progress calls; last step " + step.solver_status);
      Console.WriteLine("residual force " + info.force_max_bw.ToString("G3") + " bw; input hand of god " +
                        info.input_hand_of_god_max_bw.ToString("F3") + " bw; pelvis height at frame 0 " +
                        x[1].ToString("F3") + " m");
      bool sizes = x.Length == info.frame_count * rig.link_count * 7 &&
                   w.Length == info.frame_count * rig.joint_count * 6 &&
                   c.Length == info.frame_count * rig.contact_count * 4;
      // One call per iteration, then the last one (done = 1) when the solve ends.
      if (!sizes || progressCalls != info.total_iterations + 1) {
        Console.Error.WriteLine("unexpected result sizes or progress call count");
        return 1;
      }

      // The result on the Bullet ragdoll: with its torques, without, and the raw input.
      var vdef = new ValidateDef();
      Native.poise_validate_def_default(ref vdef);
      vdef.cycles = 1;
      var vinfo = new ValidationInfo { struct_size = (uint)Marshal.SizeOf(typeof(ValidationInfo)) };
      Check(Native.poise_result_validate(result, ref vdef, ref vinfo), ctx, "poise_result_validate");
      RagdollRun ff = vinfo.runs[Ragdoll.CleanedFeedforward], raw = vinfo.runs[Ragdoll.InputPd];
      UIntPtr frames;
      Native.poise_result_get_tracking_curve(result, Ragdoll.CleanedFeedforward, null, UIntPtr.Zero, out frames);
      Console.WriteLine("ragdoll: cleaned with feedforward " + ff.tracking_rms_mm.ToString("F2") + " mm RMS over " +
                        frames + " frames (fell " + ff.fell + "), raw input " + raw.tracking_rms_mm.ToString("F2") +
                        " mm RMS");
      if (ff.played != 1 || ff.feedforward != 1 || (ulong)frames != (ulong)ff.frames || ff.frames < 1) {
        Console.Error.WriteLine("unexpected validation info");
        return 1;
      }
      // The cleaned range exported as BVH by its extension (the whole clip, metres in the joints),
      // and an extension the library does not write refused.
      var xdef = new ExportDef();
      Native.poise_export_def_default(ref xdef);
      xdef.result = result;
      string bvh = Path.Combine(Path.GetDirectoryName(Path.GetFullPath(args[1])), "csharp_clean.bvh");
      Check(Native.poise_clip_export(clip, bvh, ref xdef), ctx, "poise_clip_export");
      int wrong = Native.poise_clip_export(clip, Path.ChangeExtension(bvh, ".obj"), ref xdef);
      bool bvhOk = File.ReadAllText(bvh).StartsWith("HIERARCHY");
      Console.WriteLine("export binding: " + Path.GetFileName(bvh) + (bvhOk ? " is BVH" : " is not BVH") +
                        ", .obj: " + Native.StatusName(wrong));
      if (!bvhOk || wrong != Status.InvalidArgument || xdef.seam_blend_frames != 6) {
        Console.Error.WriteLine("unexpected export binding behaviour");
        return 1;
      }
      // The editing binding: its defaults come back as the header gives them, and an edit
      // the library must refuse (a slope of 100 degrees) is refused with its code.
      var edef = new EditDef();
      Native.poise_edit_def_default(ref edef);
      edef.slope_deg = 100.0;
      IntPtr edited;
      int refused = Native.poise_result_edit(result, ref edef, out edited);
      Console.WriteLine("edit binding: slope step " + edef.slope_step_deg + " deg, frames step " + edef.frames_step +
                        ", a 100 degree slope: " + Native.StatusName(refused));
      if (edef.slope_step_deg != 5.0 || edef.frames_step != 3 || refused != Status.InvalidArgument ||
          edited != IntPtr.Zero) {
        Console.Error.WriteLine("unexpected edit binding behaviour");
        return 1;
      }
      return solve == Status.Ok ? 0 : 1;
    } catch (Exception e) {
      Console.Error.WriteLine(e.Message);
      return 1;
    } finally {
      Native.poise_context_destroy(ctx);  // also destroys the clip and the result; NULL is a no-op
      GC.KeepAlive(log);
      GC.KeepAlive(progress);
    }
  }
}
