// Splitting the pages' work into short main-thread tasks (the standard: none over 100 ms):
// awaiting nextTask() lets the browser paint and handle input in between.

/** Resolves in a later task of the event loop (not a microtask: the page can paint and respond). */
export const nextTask = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));
