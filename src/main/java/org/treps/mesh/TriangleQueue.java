package org.treps.mesh;

import java.util.Arrays;

/** A max-heap of triangle ids keyed by their error, with each id's position kept so a changed triangle can be moved or removed. */
final class TriangleQueue {
    private int[] heap = new int[64];
    private double[] key = new double[64];
    private int[] position = new int[64];
    private int size;

    TriangleQueue() {
        Arrays.fill(position, -1);
    }

    int size() { return size; }

    boolean contains(int t) { return t < position.length && position[t] >= 0; }

    int top() { return heap[0]; }

    double topKey() { return key[heap[0]]; }

    /** Adds {@code t}, or moves it when already queued. */
    void put(int t, double k) {
        grow(t);
        key[t] = k;
        if (position[t] >= 0) {
            int i = position[t];
            up(i);
            down(position[t]);
            return;
        }
        if (size == heap.length) heap = Arrays.copyOf(heap, size * 2);
        heap[size] = t;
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
        key = Arrays.copyOf(key, n);
    }

    private void up(int i) {
        int t = heap[i];
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (key[heap[parent]] >= key[t]) break;
            heap[i] = heap[parent];
            position[heap[i]] = i;
            i = parent;
        }
        heap[i] = t;
        position[t] = i;
    }

    private void down(int i) {
        int t = heap[i];
        while (true) {
            int child = 2 * i + 1;
            if (child >= size) break;
            if (child + 1 < size && key[heap[child + 1]] > key[heap[child]]) child++;
            if (key[heap[child]] <= key[t]) break;
            heap[i] = heap[child];
            position[heap[i]] = i;
            i = child;
        }
        heap[i] = t;
        position[t] = i;
    }
}
