"""Long calls release the GIL, report progress and stop cleanly on Ctrl-C."""

import os
import signal
import threading
import time
import unittest

from support import TINY_SCENE, PrivmapTestCase


class Interrupting(PrivmapTestCase):
    # Big enough that building it takes well over the module's 0.1 s polling slice.
    VERTICES = 40000

    def setUp(self):
        self.scene = self.privmap.Scene.load(TINY_SCENE)

    def test_ctrl_c_stops_a_roadmap_build(self):
        reports = []

        def press_ctrl_c_once(phase, done, total):
            reports.append((phase, done, total))
            if len(reports) == 1:
                os.kill(os.getpid(), signal.SIGINT)  # what Ctrl-C in a terminal sends

        start = time.monotonic()
        with self.assertRaises(KeyboardInterrupt):
            self.privmap.build_roadmap(self.scene, "arm", vertices=self.VERTICES, threads=1,
                                       progress=press_ctrl_c_once)
        stopped_after = time.monotonic() - start
        # The whole build, uninterrupted, for comparison: the interrupted one stopped early.
        start = time.monotonic()
        self.privmap.build_roadmap(self.scene, "arm", vertices=self.VERTICES, threads=1)
        whole = time.monotonic() - start
        self.assertLess(stopped_after, whole)

    def test_a_sigint_from_another_thread_stops_a_labelling(self):
        # The signal arrives while the GIL is released; the calling thread's polling of
        # Python's signal handlers notices it (the progress callback only records).
        roadmap = self.privmap.build_roadmap(self.scene, "arm", vertices=self.VERTICES)
        reports = []
        timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
        timer.start()
        with self.assertRaises(KeyboardInterrupt):
            self.privmap.label(self.scene, roadmap, rays=4096, threads=1,
                               progress=lambda *report: reports.append(report))
        timer.join()
        phase, done, total = reports[-1]
        self.assertEqual(phase, "label arm")
        self.assertLess(done, total)

    def test_an_exception_in_the_progress_callback_cancels_the_call(self):
        class Stop(Exception):
            pass

        def stop(phase, done, total):
            raise Stop()

        with self.assertRaises(Stop):
            self.privmap.build_roadmap(self.scene, "arm", vertices=self.VERTICES,
                                       progress=stop)

    def test_progress_reports_every_phase_to_its_end(self):
        from support import tiny_files

        _, roadmap_file, _ = tiny_files()
        roadmap = self.privmap.Roadmap.load(roadmap_file)
        reports = []
        self.privmap.label(self.scene, roadmap,
                           progress=lambda *report: reports.append(report))
        self.assertEqual(reports[-1], ("label arm", roadmap.edge_count, roadmap.edge_count))
        for phase, done, total in reports:
            self.assertLessEqual(done, total)

    def test_other_python_threads_run_meanwhile(self):
        ticks = []
        running = threading.Event()

        def count():
            running.set()
            while len(ticks) < 10**7 and not done.is_set():
                ticks.append(1)
                time.sleep(0.001)

        done = threading.Event()
        counter = threading.Thread(target=count)
        counter.start()
        running.wait()
        before = len(ticks)
        self.privmap.build_roadmap(self.scene, "arm", vertices=self.VERTICES // 4, threads=1)
        during = len(ticks) - before
        done.set()
        counter.join()
        self.assertGreater(during, 5)


if __name__ == "__main__":
    unittest.main()
