/*
 * DumpAlpha: sample javax.media.j3d.Alpha of the real Java3D and print the
 * values as JSON.
 *
 * Used to produce tests/data/java3d_alpha/alpha.json; see README.md in this
 * folder for the exact commands.  Each case is a list of operations (a
 * constructor, then setters) written as text, so the Python test replays the
 * very same list.  Per case the file holds the getters after the operations,
 * the sampled times and value(t) for each as float32 bits (8 hex digits, from
 * Float.floatToRawIntBits), and finished() at each time t > 0 (read with
 * pause(t) / finished() / resume(t), which leaves the start time unchanged).
 * Run it under xvfb-run: Alpha's static initialiser loads VirtualUniverse,
 * which refuses to initialise headless.
 */

import javax.media.j3d.Alpha;

import java.io.FileOutputStream;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;

public class DumpAlpha {

    /** name, then operations separated by ';' ("new a b c ..." first, then "setXxx v"). */
    static final String[][] CASES = {
        {"default", "new"},
        {"two_forever_4000", "new -1 4000"},
        {"two_once_4000", "new 1 4000"},
        {"two_three_1001", "new 3 1001"},
        {"two_zero_loops", "new 0 500"},
        {"six_trigger_phase_ramp", "new 2 1000 500 2000 500 1000"},
        {"six_forever_ramp_clamped", "new -1 0 0 4000 3000 0"},
        {"six_once_atone", "new 1 250 0 1500 0 750"},
        {"six_odd_durations", "new 4 13 7 333 111 77"},
        {"ten_inc_only", "new -1 1 0 0 2000 0 500 0 0 0"},
        {"ten_inc_ramp_atone", "new 3 1 100 50 1200 300 400 0 0 0"},
        {"ten_dec_only", "new 1 2 0 0 0 0 0 4000 0 0"},
        {"ten_dec_ramp_atzero", "new -1 2 0 0 0 0 0 4000 1000 1000"},
        {"ten_dec_ramp_clamped", "new 2 2 300 0 0 0 0 1000 900 200"},
        {"ten_dec_odd", "new 5 2 17 3 0 0 0 777 123 45"},
        {"ten_both_linear", "new -1 3 0 0 2000 0 1000 2000 0 1000"},
        {"ten_both_linear_once", "new 1 3 0 0 1000 0 1000 1000 0 1000"},
        {"ten_both_ramps", "new -1 3 0 0 2000 1000 0 2000 1000 0"},
        {"ten_both_inc_ramp_only", "new -1 3 0 0 2000 500 0 2000 0 0"},
        {"ten_both_dec_ramp_only", "new 2 3 0 0 1500 0 250 1500 400 250"},
        {"ten_both_ramps_clamped", "new 3 3 500 250 1000 800 100 600 700 100"},
        {"ten_both_trigger_phase", "new 2 3 1000 500 800 200 300 900 100 400"},
        {"ten_both_odd", "new 7 3 11 29 313 97 71 419 131 59"},
        {"ten_both_tiny", "new 50 3 0 0 3 1 1 5 2 1"},
        {"ten_mode_zero", "new -1 0 0 0 1000 0 0 1000 0 0"},
        {"ten_mode_five", "new 2 5 0 0 1000 0 0 1000 0 0"},
        {"ten_inc_zero_duration_atone", "new -1 1 0 0 0 0 1000 0 0 0"},
        {"ten_dec_zero_duration_atzero", "new -1 2 0 0 0 0 0 0 0 1000"},
        {"ten_both_zero_inc", "new 2 3 0 0 0 0 500 1000 0 500"},
        {"ten_both_zero_dec", "new 2 3 0 0 1000 0 500 0 0 500"},
        {"ten_inc_all_zero", "new 1 1 0 0 0 0 0 0 0 0"},
        {"ten_both_long_period", "new -1 3 0 0 60000 20000 30000 90000 10000 20000"},
        {"start_time_shift", "new -1 3 0 0 1000 200 500 1000 300 500;setStartTime 12345"},
        {"start_time_negative", "new 2 1 0 0 2500 600 0 0 0 0;setStartTime -4000"},
        {"setters_from_default",
            "new;setLoopCount 3;setMode 3;setTriggerTime 150;setPhaseDelayDuration 50;"
            + "setIncreasingAlphaDuration 900;setIncreasingAlphaRampDuration 200;"
            + "setAlphaAtOneDuration 300;setDecreasingAlphaDuration 700;"
            + "setDecreasingAlphaRampDuration 150;setAlphaAtZeroDuration 250"},
        {"ramp_set_before_duration",
            "new;setMode 3;setIncreasingAlphaRampDuration 800;setIncreasingAlphaDuration 1000;"
            + "setDecreasingAlphaDuration 400;setDecreasingAlphaRampDuration 300"},
        {"setters_after_ten", "new -1 3 0 0 2000 0 1000 2000 0 1000;setLoopCount 2;setMode 2;setAlphaAtZeroDuration 0"},
        {"setters_two_then_mode", "new 4 1000;setMode 3;setDecreasingAlphaDuration 500;setTriggerTime 1001"},
        {"loop_count_reserved", "new -5 3 0 0 1000 0 0 1000 0 0"},
        {"pause_resume", "new -1 3 0 0 2000 400 500 1500 300 500;pause 1000;resume 3500"},
        {"paused_now", "new 3 1 0 0 2000 0 0 0 0 0;pause 3000"},
        {"many_loops", "new 1000 1 0 0 7 2 3 0 0 0"},
    };

    static long[] nums(String[] parts) {
        long[] r = new long[parts.length - 1];
        for (int i = 1; i < parts.length; i++) {
            r[i - 1] = Long.parseLong(parts[i]);
        }
        return r;
    }

    static Alpha build(String ops) {
        Alpha a = null;
        for (String op : ops.split(";")) {
            String[] p = op.trim().split(" ");
            long[] v = nums(p);
            if (p[0].equals("new")) {
                switch (v.length) {
                    case 0: a = new Alpha(); break;
                    case 2: a = new Alpha((int) v[0], v[1]); break;
                    case 6: a = new Alpha((int) v[0], v[1], v[2], v[3], v[4], v[5]); break;
                    case 10: a = new Alpha((int) v[0], (int) v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]); break;
                    default: throw new IllegalArgumentException(op);
                }
                a.setStartTime(0L);   // the default is MasterControl.systemStartTime
                continue;
            }
            switch (p[0]) {
                case "setStartTime": a.setStartTime(v[0]); break;
                case "setLoopCount": a.setLoopCount((int) v[0]); break;
                case "setMode": a.setMode((int) v[0]); break;
                case "setTriggerTime": a.setTriggerTime(v[0]); break;
                case "setPhaseDelayDuration": a.setPhaseDelayDuration(v[0]); break;
                case "setIncreasingAlphaDuration": a.setIncreasingAlphaDuration(v[0]); break;
                case "setIncreasingAlphaRampDuration": a.setIncreasingAlphaRampDuration(v[0]); break;
                case "setAlphaAtOneDuration": a.setAlphaAtOneDuration(v[0]); break;
                case "setDecreasingAlphaDuration": a.setDecreasingAlphaDuration(v[0]); break;
                case "setDecreasingAlphaRampDuration": a.setDecreasingAlphaRampDuration(v[0]); break;
                case "setAlphaAtZeroDuration": a.setAlphaAtZeroDuration(v[0]); break;
                case "pause": a.pause(v[0]); break;
                case "resume": a.resume(v[0]); break;
                default: throw new IllegalArgumentException(op);
            }
        }
        return a;
    }

    /** The times sampled: every `step` ms over several periods, each phase boundary +-1, far times. */
    static long[] times(Alpha a) {
        long trig = a.getTriggerTime() + a.getPhaseDelayDuration();
        long inc = a.getIncreasingAlphaDuration(), one = a.getAlphaAtOneDuration();
        long dec = a.getDecreasingAlphaDuration(), zero = a.getAlphaAtZeroDuration();
        long period = Math.max(1, inc + one + dec + zero);
        int loops = a.getLoopCount() < 0 ? 3 : Math.min(a.getLoopCount(), 6);
        long start = a.getStartTime();
        long span = trig + (loops + 1) * period + 500;
        long step = 7;
        while (span / step > 1300) {
            step += 10;
        }
        TreeSet<Long> t = new TreeSet<>();
        for (long x = -70; x <= span; x += step) {
            t.add(start + x);
        }
        long[] marks = {0, inc, inc + one, inc + one + dec, period,
            a.getIncreasingAlphaRampDuration(), inc - a.getIncreasingAlphaRampDuration(),
            inc + one + a.getDecreasingAlphaRampDuration(), inc + one + dec - a.getDecreasingAlphaRampDuration()};
        for (int k = 0; k <= loops + 1; k++) {
            for (long m : marks) {
                for (long d = -1; d <= 1; d++) {
                    t.add(start + trig + k * period + m + d);
                }
            }
        }
        long[] far = {123456789L, 987654321L, 2147483647L, 2147483648L, 99999999999L,
            1L << 40, (1L << 40) + 1, (1L << 53) + 1, 1L << 62, -123456789L};
        for (long f : far) {
            t.add(f);
        }
        long[] r = new long[t.size()];
        int i = 0;
        for (long x : t) {
            r[i++] = x;
        }
        return r;
    }

    public static void main(String[] args) throws Exception {
        PrintWriter out = new PrintWriter(new OutputStreamWriter(
                new FileOutputStream(args[0]), StandardCharsets.UTF_8));
        out.print("{\"java3d_version\":\"" + javax.media.j3d.VirtualUniverse.getProperties().get("j3d.version")
                + "\",\"java_version\":\"" + System.getProperty("java.version")
                + "\",\"cases\":[");
        int total = 0;
        for (int c = 0; c < CASES.length; c++) {
            String name = CASES[c][0], ops = CASES[c][1];
            Alpha a = build(ops);
            long[] ts = times(a);
            StringBuilder times = new StringBuilder(), bits = new StringBuilder(), fin = new StringBuilder();
            for (int i = 0; i < ts.length; i++) {
                if (i > 0) times.append(',');
                times.append(ts[i]);
                bits.append(String.format("%08x", Float.floatToRawIntBits(a.value(ts[i]))));
            }
            boolean wasPaused = a.isPaused();
            if (!wasPaused) {
                for (long t : ts) {
                    if (t > 0) {
                        a.pause(t);
                        fin.append(a.finished() ? '1' : '0');
                        a.resume(t);
                    }
                }
            }
            total += ts.length;
            out.print(c > 0 ? "," : "");
            out.print("\n{\"name\":\"" + name + "\",\"ops\":\"" + ops + "\",\"getters\":{"
                    + "\"getLoopCount\":" + a.getLoopCount()
                    + ",\"getMode\":" + a.getMode()
                    + ",\"getStartTime\":" + a.getStartTime()
                    + ",\"getTriggerTime\":" + a.getTriggerTime()
                    + ",\"getPhaseDelayDuration\":" + a.getPhaseDelayDuration()
                    + ",\"getIncreasingAlphaDuration\":" + a.getIncreasingAlphaDuration()
                    + ",\"getIncreasingAlphaRampDuration\":" + a.getIncreasingAlphaRampDuration()
                    + ",\"getAlphaAtOneDuration\":" + a.getAlphaAtOneDuration()
                    + ",\"getDecreasingAlphaDuration\":" + a.getDecreasingAlphaDuration()
                    + ",\"getDecreasingAlphaRampDuration\":" + a.getDecreasingAlphaRampDuration()
                    + ",\"getAlphaAtZeroDuration\":" + a.getAlphaAtZeroDuration()
                    + ",\"isPaused\":" + a.isPaused()
                    + ",\"getPauseTime\":" + a.getPauseTime()
                    + "},\"paused_value\":\"" + (wasPaused ? String.format("%08x", Float.floatToRawIntBits(a.value())) : "")
                    + "\",\"paused_finished\":" + (wasPaused ? a.finished() : false)
                    + ",\"times\":[" + times + "],\"bits\":\"" + bits + "\",\"finished\":\"" + fin + "\"}");
        }
        out.println("\n]}");
        out.close();
        System.err.println("cases " + CASES.length + ", values " + total);
        System.exit(0);
    }
}
