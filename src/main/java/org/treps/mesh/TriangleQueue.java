package org.treps.mesh;

import java.util.Arrays;

/**
 * A max-heap of triangle ids keyed by their error, with each id's position kept so a changed triangle can be
 * moved or removed. Equal errors pop in ascending id, so the order is a total one and the greedy run does not
 * depend on how the heap happens to be laid out (which triangles it holds, in which order they came). The
 * keys sit beside the ids in heap order, so sifting reads one array region instead of chasing ids.
 *
 * <p>Four children a node, not two: half the levels to sift through (the popped slot is re-keyed from the root
 * on every step); on the sample's mesh that measured within the noise of the binary heap (docs/performance.md,
 * "The CPU round"). The pop order is the total order alone, so the arity changes no mesh (TriangleQueueTest
 * checks it against sorting).
 */
final class TriangleQueue {
    private int[] heap = new int[64];
    private double[] heapKey = new double[64];
    private int[] position = new int[64];
    private int size;

    TriangleQueue() {
        Arrays.fill(position, -1);
    }

    int size() { return size; }

    /** Empties the queue, keeping its arrays. */
    void clear() {
        for (int i = 0; i < size; i++) position[heap[i]] = -1;
        size = 0;
    }

    boolean contains(int t) { return t < position.length && position[t] >= 0; }

    int top() { return heap[0]; }

    double topKey() { return heapKey[0]; }

    /** Adds {@code t}, or moves it when already queued. */
    void put(int t, double k) {
        grow(t);
        int i = position[t];
        if (i >= 0) {
            heapKey[i] = k;
            up(i);
            down(position[t]);
            return;
        }
        if (size == heap.length) {
            heap = Arrays.copyOf(heap, size * 2);
            heapKey = Arrays.copyOf(heapKey, size * 2);
        }
        heap[size] = t;
        heapKey[size] = k;
        position[t] = size;
        up(size++);
    }

    int pop() {
        int t = heap[0];
        remove(t);
        return t;
    }

    void remove(int t) {
        if (!contains(t)) return;
        int i = position[t];
        position[t] = -1;
        size--;
        if (i == size) return;
        int last = heap[size];
        heap[i] = last;
        heapKey[i] = heapKey[size];
        position[last] = i;
        up(i);
        down(position[last]);
    }

    private void grow(int t) {
        if (t < position.length) return;
        int n = Math.max(t + 1, position.length * 2);
        int old = position.length;
        position = Arrays.copyOf(position, n);
        Arrays.fill(position, old, n, -1);
    }

    private void up(int i) {
        int t = heap[i];
        double k = heapKey[i];
        while (i > 0) {
            int parent = (i - 1) >>> 2;
            double pk = heapKey[parent];
            int pt = heap[parent];
            if (!(k > pk || (k == pk && t < pt))) break;
            heap[i] = pt;
            heapKey[i] = pk;
            position[pt] = i;
            i = parent;
        }
        heap[i] = t;
        heapKey[i] = k;
        position[t] = i;
    }

    private void down(int i) {
        int t = heap[i];
        double k = heapKey[i];
        int n = size;
        while (true) {
            int first = 4 * i + 1;
            if (first >= n) break;
            // the child that pops first: the comparison written out, as C1 (which runs `treps mesh`) keeps calls in loops
            int child = first, ct = heap[first];
            double ck = heapKey[first];
            for (int c = first + 1, end = first + 4 < n ? first + 4 : n; c < end; c++) {
                double ok = heapKey[c];
                int ot = heap[c];
                if (ok > ck || (ok == ck && ot < ct)) {
                    child = c;
                    ck = ok;
                    ct = ot;
                }
            }
            if (!(ck > k || (ck == k && ct < t))) break;
            heap[i] = ct;
            heapKey[i] = ck;
            position[ct] = i;
            i = child;
        }
        heap[i] = t;
        heapKey[i] = k;
        position[t] = i;
    }
}
