/** `text` without the BVH joint `name`: its child takes its offset, its channels leave every frame. */
export function withoutJoint(text: string, name: string): string;
