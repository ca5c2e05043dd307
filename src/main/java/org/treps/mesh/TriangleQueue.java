package org.treps.mesh;

import java.util.Arrays;

/**
 * A max-heap of triangle ids keyed by their error, with each id's position kept so a changed triangle can be
 * moved or removed. Equal errors pop in ascending id, so the order is a total one and the greedy run does not
 * depend on how the heap happens to be laid out (which triangles it holds, in which order they came). The
 * keys sit beside the ids in heap order, so sifting reads one array region instead of chasing ids.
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

    /** Whether (key k, id t) pops before (key l, id u). */
    private static boolean before(double k, int t, double l, int u) {
        return k > l || (k == l && t < u);
    }

    private void up(int i) {
        int t = heap[i];
        double k = heapKey[i];
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (!before(k, t, heapKey[parent], heap[parent])) break;
            heap[i] = heap[parent];
            heapKey[i] = heapKey[parent];
            position[heap[i]] = i;
            i = parent;
        }
        heap[i] = t;
        heapKey[i] = k;
        position[t] = i;
    }

    private void down(int i) {
        int t = heap[i];
        double k = heapKey[i];
        while (true) {
            int child = 2 * i + 1;
            if (child >= size) break;
            if (child + 1 < size && before(heapKey[child + 1], heap[child + 1], heapKey[child], heap[child])) child++;
            if (!before(heapKey[child], heap[child], k, t)) break;
            heap[i] = heap[child];
            heapKey[i] = heapKey[child];
            position[heap[i]] = i;
            i = child;
        }
        heap[i] = t;
        heapKey[i] = k;
        position[t] = i;
    }
}
