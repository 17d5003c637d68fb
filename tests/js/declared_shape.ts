// Checks a runtime value against a type declared in a .d.ts file, read with the
// TypeScript compiler: every key the value has must be declared, every declared
// key that is not optional must be there, and each value must be of its declared
// kind (number, string, boolean, string literal, array, tuple, typed array of that
// constructor, function, nested object), recursively. Used on the objects the
// WebAssembly core returns (tests/js/core_shapes.test.ts), whose one description is
// bindings/crossquad.d.mts.
import ts from 'typescript';

const typedArrays = new Set([
  'Float64Array',
  'Float32Array',
  'Int32Array',
  'Uint32Array',
  'Int16Array',
  'Uint16Array',
  'Int8Array',
  'Uint8Array',
]);

export class DeclaredShapes {
  private readonly checker: ts.TypeChecker;
  private readonly source: ts.SourceFile;

  constructor(file: string) {
    const program = ts.createProgram([file], {
      strict: true,
      noEmit: true,
      target: ts.ScriptTarget.ES2022,
      module: ts.ModuleKind.ESNext,
      lib: ['lib.es2022.d.ts'],
      types: [],
    });
    this.checker = program.getTypeChecker();
    const source = program.getSourceFile(file);
    if (!source) throw new Error(`cannot read ${file}`);
    this.source = source;
  }

  /** The exported interface or type alias `name`. */
  type(name: string): ts.Type {
    for (const statement of this.source.statements)
      if ((ts.isInterfaceDeclaration(statement) || ts.isTypeAliasDeclaration(statement)) && statement.name.text === name)
        return this.checker.getTypeAtLocation(statement.name);
    throw new Error(`no type ${name} is declared`);
  }

  /** The success member ({ ok: true } & T) of the declared return type of `iface.method`. */
  successOf(iface: string, method: string): ts.Type {
    const property = this.type(iface).getProperty(method);
    if (!property) throw new Error(`${iface} declares no ${method}`);
    const signature = this.checker.getTypeOfSymbol(property).getCallSignatures()[0];
    if (!signature) throw new Error(`${iface}.${method} is not a method`);
    const result = this.checker.getReturnTypeOfSignature(signature);
    const members = result.isUnion() ? result.types : [result];
    const success = members.find((t) => {
      const ok = t.getProperty('ok');
      return ok !== undefined && this.checker.typeToString(this.checker.getTypeOfSymbol(ok)) === 'true';
    });
    if (!success) throw new Error(`${iface}.${method} returns no { ok: true } member`);
    return success;
  }

  /** What is wrong with `value` as a `type` (empty when nothing), each problem with its path. */
  problems(value: unknown, type: ts.Type, path = '$'): string[] {
    const c = this.checker;
    const name = c.typeToString(type);
    const f = type.flags;
    if (f & ts.TypeFlags.Any || f & ts.TypeFlags.Unknown) return [];
    if (f & ts.TypeFlags.Number) return typeof value === 'number' ? [] : [`${path}: ${describe(value)}, declared number`];
    if (f & ts.TypeFlags.String) return typeof value === 'string' ? [] : [`${path}: ${describe(value)}, declared string`];
    if (f & ts.TypeFlags.Boolean || f & ts.TypeFlags.BooleanLiteral) {
      if (typeof value !== 'boolean') return [`${path}: ${describe(value)}, declared ${name}`];
      return f & ts.TypeFlags.BooleanLiteral && String(value) !== name ? [`${path}: ${value}, declared ${name}`] : [];
    }
    if (type.isStringLiteral()) return value === type.value ? [] : [`${path}: ${describe(value)}, declared ${name}`];
    if (type.isNumberLiteral()) return value === type.value ? [] : [`${path}: ${describe(value)}, declared ${name}`];
    if (type.isUnion()) {
      const tried = type.types.map((t) => this.problems(value, t, path));
      if (tried.some((p) => p.length === 0)) return [];
      return tried.reduce((a, b) => (b.length < a.length ? b : a));
    }
    const symbol = type.getSymbol();
    if (symbol && typedArrays.has(symbol.getName())) {
      const actual = (value as { constructor?: { name?: string } } | null)?.constructor?.name;
      return actual === symbol.getName() ? [] : [`${path}: ${actual ?? describe(value)}, declared ${symbol.getName()}`];
    }
    if (type.getCallSignatures().length > 0) return typeof value === 'function' ? [] : [`${path}: ${describe(value)}, declared a function`];
    if (c.isTupleType(type)) {
      const items = c.getTypeArguments(type as ts.TypeReference);
      if (!Array.isArray(value) || value.length !== items.length) return [`${path}: ${describe(value)}, declared ${name}`];
      return items.flatMap((t, i) => this.problems(value[i], t, `${path}[${i}]`));
    }
    if (c.isArrayType(type)) {
      if (!Array.isArray(value)) return [`${path}: ${describe(value)}, declared ${name}`];
      const item = c.getTypeArguments(type as ts.TypeReference)[0]!;
      return value.flatMap((v, i) => this.problems(v, item, `${path}[${i}]`));
    }
    if (f & ts.TypeFlags.Object || f & ts.TypeFlags.Intersection) {
      if (typeof value !== 'object' || value === null || Array.isArray(value)) return [`${path}: ${describe(value)}, declared ${name}`];
      const record = value as Record<string, unknown>;
      const declared = c.getPropertiesOfType(type);
      const names = new Set(declared.map((p) => p.getName()));
      const out: string[] = [];
      for (const key of Object.keys(record)) if (!names.has(key)) out.push(`${path}.${key}: not declared in ${name}`);
      for (const p of declared) {
        const v = record[p.getName()];
        if (v === undefined) {
          if (!(p.flags & ts.SymbolFlags.Optional)) out.push(`${path}.${p.getName()}: missing`);
          continue;
        }
        out.push(...this.problems(v, c.getNonNullableType(c.getTypeOfSymbol(p)), `${path}.${p.getName()}`));
      }
      return out;
    }
    return [`${path}: cannot check the declared type ${name}`];
  }
}

function describe(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'object') return (value as object).constructor?.name ?? 'an object';
  return `${typeof value} ${JSON.stringify(value)}`.slice(0, 60);
}
